#include "latency_stats.h"

#include <algorithm>

namespace bondsim::ipc::bench {

LatencyStats summarize(std::vector<std::int64_t> ns) {
  LatencyStats s;
  s.n = ns.size();
  if (ns.empty()) return s;
  std::sort(ns.begin(), ns.end());
  // Nearest-rank percentiles: no interpolation, every figure is a measured sample.
  auto rank = [&](double q) {
    const auto i = static_cast<std::size_t>(q * static_cast<double>(ns.size() - 1) + 0.5);
    return static_cast<double>(ns[std::min(i, ns.size() - 1)]) / 1000.0;
  };
  s.median_us = rank(0.5);
  s.p99_us = rank(0.99);
  s.max_us = static_cast<double>(ns.back()) / 1000.0;
  return s;
}

}  // namespace bondsim::ipc::bench
