#include "visual/serve/frame_schedule.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "visual/render/sequence/trajectory.h"

namespace bondsim::visual {

FrameSchedule::FrameSchedule(double fps) : fps_(fps) {
  if (!(fps > 0.0) || !std::isfinite(fps))
    throw std::invalid_argument("frames per second must be a positive number");
}

ScheduledFrame FrameSchedule::interpolated(std::size_t k, double tk, double t, std::span<const double> q) const {
  ScheduledFrame f;
  f.index = k;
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
  return f;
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
    const double tk = frame_time(next_, fps_);
    if (!(tk < t)) break;
    // The values come from the two states around tk (t_previous <= tk < t), the bracket
    // Trajectory::at uses, even when the frame is held back below.
    if (!held_ || held_->index != next_) held_ = interpolated(next_, tk, t, q);
    // Due once a state is past frame k by more than rounding. A state on the solver's
    // grid (5560 * 0.001 = 5.5600000000000005) is *at* frame 139 (139 / 25 =
    // 5.5599999999999996), not after it: the slack frame_count uses for a trajectory's
    // end. Such a frame waits for a later state; if none comes it is the run's end instant.
    const double frames_before_t = t * fps_;
    if (!(frames_before_t - static_cast<double>(next_) > frame_rounding_slack(frames_before_t))) break;
    due.push_back(std::move(*held_));
    held_.reset();
    ++next_;
  }
  have_previous_ = true;
  t_previous_ = t;
  q_previous_.assign(q.begin(), q.end());
}

}  // namespace bondsim::visual
