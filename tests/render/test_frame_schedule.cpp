// The frame schedule of a sequence and the interpolation of joint values between CSV
// rows (visual/render/sequence/trajectory.h), against values worked out by hand.

#include <gtest/gtest.h>

#include "visual/render/sequence/trajectory.h"

namespace bv = bondsim::visual;

// Frames cover [0, T): frame k (t = k / fps) exists when k / fps < T, as in a live run
// (tests/cosim/test_frame_schedule.cpp counts the same frames from the exchanged states).
TEST(FrameSchedule, FramesCoverZeroUpToTheLastRowsTime) {
  EXPECT_EQ(bv::frame_count(0.0, 25.0), 0u);
  EXPECT_EQ(bv::frame_count(0.001, 25.0), 1u);   // frame 0 only
  EXPECT_EQ(bv::frame_count(1.0, 25.0), 25u);    // 0 .. 0.96 s
  EXPECT_EQ(bv::frame_count(1.039, 25.0), 26u);  // 0 .. 1.00 s
  EXPECT_EQ(bv::frame_count(1.04, 25.0), 26u);   // 1.04 s is the end instant
  EXPECT_EQ(bv::frame_count(1.041, 25.0), 27u);
  EXPECT_EQ(bv::frame_count(25.0, 25.0), 625u);  // Eq. 3's 25 s: frames 0..624
  // Products a few ulps off a whole frame count as that frame: the end instant.
  EXPECT_EQ(bv::frame_count(280 * 0.001, 25.0), 7u);   // 0.28 * 25 = 7.000000000000001
  EXPECT_EQ(bv::frame_count(0.29, 100.0), 29u);        // 0.29 * 100 = 28.999999999999996
  EXPECT_DOUBLE_EQ(bv::frame_time(625, 25.0), 25.0);
  EXPECT_THROW(bv::frame_count(1.0, 0.0), std::invalid_argument);
  EXPECT_THROW(bv::frame_count(-1.0, 25.0), std::invalid_argument);
}

TEST(FrameSchedule, LinearInterpolationBetweenRowsAndHoldOutside) {
  bv::Trajectory t;
  t.times_s = {0.5, 1.0, 2.0};
  t.values = {{0.0, 10.0}, {1.0, 20.0}, {3.0, 0.0}};
  EXPECT_EQ(t.at(0.0), (std::vector<double>{0.0, 10.0}));   // before the first row: held
  EXPECT_EQ(t.at(0.5), (std::vector<double>{0.0, 10.0}));
  EXPECT_EQ(t.at(0.75), (std::vector<double>{0.5, 15.0}));
  EXPECT_EQ(t.at(1.5), (std::vector<double>{2.0, 10.0}));
  EXPECT_EQ(t.at(2.0), (std::vector<double>{3.0, 0.0}));
  EXPECT_EQ(t.at(9.0), (std::vector<double>{3.0, 0.0}));    // after the last: held
}

TEST(FrameSchedule, RepeatedTimeTakesTheLaterRowFromThenOn) {
  bv::Trajectory t;
  t.times_s = {0.0, 1.0, 1.0, 2.0};
  t.values = {{0.0}, {1.0}, {5.0}, {7.0}};
  EXPECT_EQ(t.at(0.5), (std::vector<double>{0.5}));  // approaching the event: first row at t = 1
  EXPECT_EQ(t.at(1.0), (std::vector<double>{5.0}));
  EXPECT_EQ(t.at(1.5), (std::vector<double>{6.0}));
  bv::Trajectory starts_with_event;
  starts_with_event.times_s = {0.0, 0.0, 1.0};
  starts_with_event.values = {{1.0}, {2.0}, {4.0}};
  EXPECT_EQ(starts_with_event.at(0.0), (std::vector<double>{2.0}));
}
