#include "visual/render/sequence/trajectory.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace bondsim::visual {

std::vector<double> Trajectory::at(double t) const {
  if (times_s.empty()) throw std::logic_error("Trajectory::at on an empty trajectory");
  if (t <= times_s.front()) {
    // Hold the first value, but if the first time repeats take its last row.
    const auto last_at_front = std::upper_bound(times_s.begin(), times_s.end(), times_s.front());
    return values[static_cast<std::size_t>(last_at_front - times_s.begin()) - 1];
  }
  if (t >= times_s.back()) return values.back();
  // times_s[i - 1] <= t < times_s[i], so the two times differ.
  const auto i = static_cast<std::size_t>(std::upper_bound(times_s.begin(), times_s.end(), t) - times_s.begin());
  const double t0 = times_s[i - 1], t1 = times_s[i];
  const double w = (t - t0) / (t1 - t0);
  std::vector<double> q(values[i].size());
  for (std::size_t j = 0; j < q.size(); ++j) q[j] = values[i - 1][j] + w * (values[i][j] - values[i - 1][j]);
  return q;
}

std::size_t frame_count(double end_time_s, double fps) {
  if (!(fps > 0.0) || !std::isfinite(fps)) throw std::invalid_argument("frames per second must be positive");
  if (!(end_time_s >= 0.0) || !std::isfinite(end_time_s))
    throw std::invalid_argument("the trajectory must end at a time >= 0");
  const double frames = end_time_s * fps;
  return static_cast<std::size_t>(std::ceil(std::max(0.0, frames - frame_rounding_slack(frames))));
}

}  // namespace bondsim::visual
