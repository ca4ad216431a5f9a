// The frame schedule of a live co-simulation (visual/serve/frame_schedule.h): one frame
// every 1/fps of simulated time, whatever the exchange interval, with the joint values
// a trajectory CSV would give at that time (checked against the render command's own
// Trajectory::at, an independent implementation of the same interpolation rule).

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "visual/render/sequence/trajectory.h"
#include "visual/serve/frame_schedule.h"

namespace bv = bondsim::visual;

namespace {

// Feeds every sample, collects the frames.
std::vector<bv::ScheduledFrame> schedule(const bv::Trajectory& tr, double fps) {
  bv::FrameSchedule s(fps);
  std::vector<bv::ScheduledFrame> due;
  for (std::size_t i = 0; i < tr.times_s.size(); ++i) s.push(tr.times_s[i], tr.values[i], due);
  return due;
}

bv::Trajectory grid(double dt, std::size_t steps, std::size_t joints) {
  bv::Trajectory tr;
  for (std::size_t k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * dt;  // as the solver computes its exchange times
    tr.times_s.push_back(t);
    std::vector<double> q(joints);
    for (std::size_t j = 0; j < joints; ++j) q[j] = std::sin(t * static_cast<double>(j + 1));
    tr.values.push_back(q);
  }
  return tr;
}

}  // namespace

TEST(CosimFrameSchedule, TwentyFiveSecondsAtTwentyFiveFpsGive625Frames) {
  const auto frames = schedule(grid(0.001, 25000, 6), 25.0);
  ASSERT_EQ(frames.size(), 625u);  // [0, 25) s: frame 625 would show t = 25 s, the run's end instant
  for (std::size_t k = 0; k < frames.size(); ++k) {
    EXPECT_EQ(frames[k].index, k);
    EXPECT_EQ(frames[k].t, static_cast<double>(k) / 25.0);
  }
}

// After every state of a 1 ms grid (times i * 0.001 as the solver computes them, many a
// few ulps off the decimal), the frames made are those of [0, i ms): ceil(i / 40) at
// 25 fps, counted in integers. An interrupted run ends at any such state, and its frames
// must match its rows: 5560 * 0.001 > 139 / 25 in doubles, yet frame 139 is not before it.
TEST(CosimFrameSchedule, FramesAfterEachGridStateAreThoseStrictlyBeforeIt) {
  bv::FrameSchedule s(25.0);
  std::vector<bv::ScheduledFrame> due;
  const std::vector<double> q{0.0};
  for (std::size_t i = 0; i <= 25000; ++i) {
    s.push(static_cast<double>(i) * 0.001, q, due);
    ASSERT_EQ(s.frames_scheduled(), (i + 39) / 40) << "after the state at " << i << " ms";
    // The render command's count for a trajectory ending there: the same rule.
    ASSERT_EQ(bv::frame_count(static_cast<double>(i) * 0.001, 25.0), (i + 39) / 40) << i << " ms";
  }
  // The same at 30 fps, whose frame times are not on the millisecond grid except every
  // 100 ms: frames k with k / 30 < i / 1000, i.e. 1000 k < 30 i.
  bv::FrameSchedule s30(30.0);
  for (std::size_t i = 0; i <= 5000; ++i) {
    s30.push(static_cast<double>(i) * 0.001, q, due);
    ASSERT_EQ(s30.frames_scheduled(), (30 * i + 999) / 1000) << "after the state at " << i << " ms";
    ASSERT_EQ(bv::frame_count(static_cast<double>(i) * 0.001, 30.0), (30 * i + 999) / 1000) << i << " ms";
  }
  // A frame held back at such a state still gets the values of the two states around
  // its time, as the trajectory interpolation gives them, to the bit.
  const bv::Trajectory tr = grid(0.001, 25000, 3);
  const auto frames = schedule(tr, 25.0);
  ASSERT_EQ(frames.size(), 625u);
  for (const auto& f : frames) ASSERT_EQ(f.q, tr.at(f.t)) << "frame " << f.index;
}

TEST(CosimFrameSchedule, OneFramePerPeriodNotPerExchange) {
  // Exchanges every 1 ms for 1 s at 10 fps: 10 frames, not 1001.
  EXPECT_EQ(schedule(grid(0.001, 1000, 1), 10.0).size(), 10u);
  // Exchanges coarser than frames (every 0.1 s at 25 fps): several frames per exchange.
  EXPECT_EQ(schedule(grid(0.1, 10, 1), 25.0).size(), 25u);
  // A run that ends between frames: frames up to the last one before its end.
  EXPECT_EQ(schedule(grid(0.001, 130, 1), 25.0).size(), 4u);  // 0, 0.04, 0.08, 0.12 < 0.13
}

TEST(CosimFrameSchedule, ValuesEqualTheTrajectoryInterpolationBitForBit) {
  // Irregular sample times (as around events), and exchanges coarser than frames.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> step(1e-4, 0.09), value(-3.0, 3.0);
  bv::Trajectory tr;
  double t = 0.0;
  for (int i = 0; i < 400; ++i) {
    tr.times_s.push_back(t);
    tr.values.push_back({value(rng), value(rng), value(rng)});
    t += step(rng);
  }
  const auto frames = schedule(tr, 30.0);
  ASSERT_GT(frames.size(), 100u);
  for (const auto& f : frames) {
    const std::vector<double> expected = tr.at(f.t);
    ASSERT_EQ(f.q.size(), expected.size());
    for (std::size_t j = 0; j < expected.size(); ++j) EXPECT_EQ(f.q[j], expected[j]) << "frame " << f.index;
  }
}

TEST(CosimFrameSchedule, FirstValuesHeldBeforeTheFirstState) {
  bv::FrameSchedule s(10.0);
  std::vector<bv::ScheduledFrame> due;
  const std::vector<double> a{1.0}, b{2.0};
  s.push(0.25, a, due);  // the run starts at 0.25 s: frames 0, 1, 2 are before it
  s.push(0.35, b, due);
  ASSERT_EQ(due.size(), 4u);  // t = 0, 0.1, 0.2 held; 0.3 interpolated
  for (int k = 0; k < 3; ++k) EXPECT_EQ(due[static_cast<std::size_t>(k)].q[0], 1.0);
  EXPECT_NEAR(due[3].q[0], 1.5, 1e-12);  // halfway, up to the rounding of 0.3 - 0.25
}

TEST(CosimFrameSchedule, RejectsTimeGoingBackAndChangingWidth) {
  bv::FrameSchedule s(25.0);
  std::vector<bv::ScheduledFrame> due;
  const std::vector<double> one{0.0}, two{0.0, 0.0};
  s.push(1.0, one, due);
  EXPECT_THROW(s.push(0.5, one, due), std::invalid_argument);
  EXPECT_THROW(s.push(1.5, two, due), std::invalid_argument);
  EXPECT_THROW(bv::FrameSchedule(0.0), std::invalid_argument);
  EXPECT_THROW(bv::FrameSchedule(-1.0), std::invalid_argument);
}
