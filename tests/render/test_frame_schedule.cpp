// The frame schedule of a sequence and the interpolation of joint values between CSV
// rows (visual/render/sequence/trajectory.h), against values worked out by hand.

#include <gtest/gtest.h>

#include "visual/render/sequence/trajectory.h"

namespace bv = bondsim::visual;

TEST(FrameSchedule, FramesRunFromZeroToTheLastWholeFrame) {
  EXPECT_EQ(bv::frame_count(0.0, 25.0), 1u);
  EXPECT_EQ(bv::frame_count(1.0, 25.0), 26u);
  EXPECT_EQ(bv::frame_count(1.039, 25.0), 26u);
  EXPECT_EQ(bv::frame_count(1.04, 25.0), 27u);
  EXPECT_EQ(bv::frame_count(25.0, 25.0), 626u);  // Eq. 3's 25 s: frames 0..625
  EXPECT_EQ(bv::frame_count(0.1, 30.0), 4u);     // 0.1 * 30 = 2.9999999999999996 in binary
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
