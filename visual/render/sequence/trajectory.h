#pragma once
// A joint trajectory sampled in time (from the dynamics' CSV output) and the frame
// schedule of a rendered sequence: frame k shows time k / fps, for the k with
// k / fps < T, T the last sample time (frames cover [0, T), as a live co-simulation's do:
// visual/serve/frame_schedule.h); between samples joint values are interpolated
// linearly, before the first and after the last they are held.

#include <algorithm>
#include <cstddef>
#include <vector>

namespace bondsim::visual {

struct Trajectory {
  std::vector<double> times_s;              // non-decreasing
  std::vector<std::vector<double>> values;  // values[row][joint]: rad or mm, joint 1 first
  std::size_t joint_count() const { return values.empty() ? 0 : values.front().size(); }

  // Joint values at time t (s).  Where times repeat (an event), the last row at that
  // time wins from then on.  Precondition: at least one row.
  std::vector<double> at(double t) const;
  double end_time() const { return times_s.back(); }
};

// Frames of a sequence at `fps` over [0, end_time_s): ceil(end * fps), so 25 s at 25 fps
// is 625 frames (0 .. 624; the frame at t = 25 s, the end instant, is not made) and an
// end at t = 0 gives none.  A product like 25 s * 25 fps that lands on an integer up to
// rounding counts as that integer.  Throws std::invalid_argument for fps <= 0 or a
// negative end time.
std::size_t frame_count(double end_time_s, double fps);
inline double frame_time(std::size_t k, double fps) { return static_cast<double>(k) / fps; }

// How far a time, counted in frames (t * fps), may be from a whole frame and still be on
// it: 1e-9 of a frame, relative, which absorbs the rounding of t * fps (0.1 * 30, or a
// solver's grid time 5560 * 0.001 at 25 fps), far below a frame at any sensible rate.
// Shared by frame_count and the live schedule (visual/serve/frame_schedule.h).
inline double frame_rounding_slack(double frames) { return 1e-9 * std::max(1.0, frames); }

}  // namespace bondsim::visual
