#pragma once
// Round-trip samples -> the figures the benchmark reports.

#include <cstdint>
#include <vector>

namespace bondsim::ipc::bench {

struct LatencyStats {
  std::size_t n = 0;
  double median_us = 0, p99_us = 0, max_us = 0;
};

// `ns` is taken by value: it is sorted.
LatencyStats summarize(std::vector<std::int64_t> ns);

}  // namespace bondsim::ipc::bench
