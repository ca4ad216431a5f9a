#pragma once
// Which frames a co-simulation yields, from the states the dynamics sends as it runs.
// Frame k shows simulated time k / fps (not one frame per exchange).  The visualizer does
// not know the run's end in advance, so frame k is produced once a state with t > k / fps
// has arrived: its joint values are interpolated linearly between the two exchanged states
// around k / fps (t_a <= k / fps < t_b), with the same formula as a trajectory CSV
// (visual/render/sequence/trajectory.h), so the frames of a live run equal those that
// `bondsim-visual render --trajectory` makes from its results CSV.  Before the first
// state the first values are held.  A frame at exactly the last state's time is not
// produced: frames cover [0, t_last), so a 25 s run at 25 fps gives the 625 frames of a
// 25 s video.  "Exactly" allows for rounding (1e-9 of a frame): a state at 5560 * 0.001 s
// is at frame 139 (139 / 25 s), though the double is a few ulps past it.

#include <cstddef>
#include <optional>
#include <span>
#include <vector>

namespace bondsim::visual {

struct ScheduledFrame {
  std::size_t index = 0;  // k: frame_%05d.png
  double t = 0.0;         // k / fps, s
  std::vector<double> q;  // joint values at t, scene units (rad, mm)
};

class FrameSchedule {
 public:
  // Throws std::invalid_argument unless fps is positive and finite.
  explicit FrameSchedule(double fps);

  // The state exchanged at time t; appends every frame that became due to `due` (in
  // order).  Throws std::invalid_argument if t is earlier than the previous state's time
  // or the number of values changes.
  void push(double t, std::span<const double> q, std::vector<ScheduledFrame>& due);

  std::size_t frames_scheduled() const { return next_; }
  double fps() const { return fps_; }

 private:
  // Frame k at tk from the previous state and this one (t, q).
  ScheduledFrame interpolated(std::size_t k, double tk, double t, std::span<const double> q) const;

  double fps_;
  std::size_t next_ = 0;
  bool have_previous_ = false;
  double t_previous_ = 0.0;
  std::vector<double> q_previous_;
  std::optional<ScheduledFrame> held_;  // frame next_, computed, at the latest state's time
};

}  // namespace bondsim::visual
