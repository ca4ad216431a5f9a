#include "visual/serve/frame_schedule.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace bondsim::visual {

FrameSchedule::FrameSchedule(double fps) : fps_(fps) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw std::invalid_argument("frames per second must be a positive number");
}

void FrameSchedule::push(double t, std::span<const double> q, std::vector<ScheduledFrame>& due) {
  if (have_previous_) {
    if (t < t_previous_)
      throw std::invalid_argument("a state at t = " + std::to_string(t) + " s after one at t = " +
                                  std::to_string(t_previous_) + " s, expected non-decreasing times");
    if (q.size() != q_previous_.size())
      throw std::invalid_argument("a state with " + std::to_string(q.size()) + " values after one with " +
                                  std::to_string(q_previous_.size()));
  }
  for (;;) {
    // Computed from k, never accumulated, so frame k is at k / fps to the last bit.
    const double tk = static_cast<double>(next_) / fps_;
    if (!(tk < t)) break;
    ScheduledFrame f;
    f.index = next_;
    f.t = tk;
    if (!have_previous_ || tk <= t_previous_) {
      // Before the first state (or at the previous one, w = 0): its values as they are.
      if (have_previous_)
        f.q = q_previous_;
      else
        f.q.assign(q.begin(), q.end());
    } else {
      const double w = (tk - t_previous_) / (t - t_previous_);
      f.q.resize(q.size());
      for (std::size_t j = 0; j < q.size(); ++j) f.q[j] = q_previous_[j] + w * (q[j] - q_previous_[j]);
    }
    due.push_back(std::move(f));
    ++next_;
  }
  have_previous_ = true;
  t_previous_ = t;
  q_previous_.assign(q.begin(), q.end());
}

}  // namespace bondsim::visual
