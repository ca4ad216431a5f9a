#pragma once
// What the fake visualizer (ipc_test_peer server) answers and the fake dynamics sends,
// shared by both processes so each side can check the other bit for bit: the joint
// values are dyadic fractions and the probe points sums of small multiples of them, so
// every operation is exact in binary64 and no tolerance is needed.

#include <cstdint>
#include <vector>

#include "ipc/protocol/messages.h"

namespace bondsim::ipc::testing {

inline std::vector<double> fake_joints(std::uint64_t seq, std::size_t n) {
  std::vector<double> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = static_cast<double>(seq + i) / 1024.0 - 3.0;
  return q;
}

inline double fake_time(std::uint64_t seq) { return static_cast<double>(seq) * 0.001; }

inline ProbeReply fake_probes(const State& s, std::size_t probes) {
  ProbeReply r{s.seq, s.t, {}};
  double weighted = 0.0;
  for (std::size_t i = 0; i < s.values.size(); ++i) weighted += static_cast<double>(i + 1) * s.values[i];
  for (std::size_t k = 0; k < probes; ++k) {
    r.points.push_back({weighted + 1000.0 * static_cast<double>(k), s.t * 1000.0, static_cast<double>(s.seq)});
  }
  return r;
}

}  // namespace bondsim::ipc::testing
