// Reading joint trajectories from CSV (visual/render/sequence/trajectory_csv.h): units
// from the column names, columns matched by name, and every error with FILE:LINE:COL.

#include <gtest/gtest.h>

#include <numbers>

#include "visual/render/sequence/trajectory_csv.h"

namespace bv = bondsim::visual;
using bv::JointType;

namespace {

const std::vector<JointType> two_revolute = {JointType::Revolute, JointType::Revolute};

// The error message for `text`, or "" if it parses.
std::string error_of(const std::string& text, const std::vector<JointType>& joints = two_revolute) {
  try {
    bv::parse_trajectory_csv(text, "traj.csv", joints);
  } catch (const bv::TrajectoryCsvError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(TrajectoryCsv, ReadsTheDynamicsOutputForm) {
  const bv::Trajectory t = bv::parse_trajectory_csv("t_s,q1_rad,q2_rad\n0,0,0.5\n0.1,-0.25,1e-3\n", "a.csv", two_revolute);
  ASSERT_EQ(t.times_s, (std::vector<double>{0.0, 0.1}));
  ASSERT_EQ(t.values.size(), 2u);
  EXPECT_EQ(t.values[0], (std::vector<double>{0.0, 0.5}));
  EXPECT_EQ(t.values[1], (std::vector<double>{-0.25, 1e-3}));
  EXPECT_EQ(t.joint_count(), 2u);
}

TEST(TrajectoryCsv, DegreesAreConvertedAndMillimetresKept) {
  const std::vector<JointType> joints = {JointType::Revolute, JointType::Prismatic};
  const bv::Trajectory t = bv::parse_trajectory_csv("t_s,q1_deg,q2_mm\n0,90,12.5\n", "a.csv", joints);
  // Exactly the product pi/180 * 90 as the parser computes it.
  EXPECT_DOUBLE_EQ(t.values[0][0], std::numbers::pi / 2);
  EXPECT_EQ(t.values[0][1], 12.5);
}

TEST(TrajectoryCsv, ColumnsMatchByNameAndOthersAreIgnored) {
  const bv::Trajectory t = bv::parse_trajectory_csv(
      "# written by bondsim\n"
      "q2_rad, tip_x_mm , t_s ,q1_dot_rad_s,q1_rad,q3_rad\r\n"
      "\n"
      " 2 , 999 , 0.5 , 7 , +1 , 8\r\n",
      "a.csv", two_revolute);
  EXPECT_EQ(t.times_s, (std::vector<double>{0.5}));
  EXPECT_EQ(t.values[0], (std::vector<double>{1.0, 2.0}));  // q3 is beyond the joints: ignored
}

TEST(TrajectoryCsv, RepeatedTimesAreAllowedDecreasingAreNot) {
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0,0\n0.5,1,1\n0.5,2,2\n"), "");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0,0\n0.5,1,1\n0.25,2,2\n"),
            "traj.csv:4:1: error: time 0.25 is before the previous row's 0.5, expected non-decreasing times");
}

TEST(TrajectoryCsv, HeaderErrorsNameTheColumnAndWhatWasExpected) {
  EXPECT_EQ(error_of(""), "traj.csv:1:1: error: empty file, expected a header line such as t_s,q1_rad,...");
  EXPECT_EQ(error_of("time,q1_rad,q2_rad\n0,0,0\n"),
            "traj.csv:1:1: error: no time column (found time, q1_rad, q2_rad), expected t_s");
  EXPECT_EQ(error_of("t_s,q1_rad,q2\n0,0,0\n"),
            "traj.csv:1:1: error: no column for joint 2 (found t_s, q1_rad, q2), expected q2_rad or q2_deg");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_mm\n0,0,0\n"),
            "traj.csv:1:12: error: column 'q2_mm' is in mm but joint 2 is revolute, expected q2_rad or q2_deg");
  EXPECT_EQ(error_of("t_s,q1_deg\n0,0\n", {JointType::Prismatic}),
            "traj.csv:1:5: error: column 'q1_deg' is in deg but joint 1 is prismatic, expected q1_mm");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad,q1_deg\n0,0,0,0\n"),
            "traj.csv:1:19: error: a second column for joint 1 ('q1_deg' after 'q1_rad'), expected one");
  EXPECT_EQ(error_of("t_s,q1_rad,t_s,q2_rad\n"), "traj.csv:1:12: error: a second t_s column, expected one");
}

TEST(TrajectoryCsv, RowErrorsGiveLineAndColumn) {
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0,0\n0.1, abc ,0\n"),
            "traj.csv:3:6: error: 'abc' is not a finite number, expected the value of q1_rad");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0,nan\n"),
            "traj.csv:2:5: error: 'nan' is not a finite number, expected the value of q2_rad");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0\n"), "traj.csv:2:4: error: 2 fields, expected 3 as in the header");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n0,0,0,4\n"), "traj.csv:2:7: error: 4 fields, expected 3 as in the header");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n1.5e,0,0\n"),
            "traj.csv:2:1: error: '1.5e' is not a finite number, expected the time t_s");
  EXPECT_EQ(error_of("t_s,q1_rad,q2_rad\n"),
            "traj.csv:2:1: error: no data rows, expected at least one row after the header");
}

TEST(TrajectoryCsv, UnreadableFileIsNamed) {
  try {
    bv::load_trajectory_csv("/nonexistent/traj.csv", two_revolute);
    FAIL() << "no error";
  } catch (const bv::TrajectoryCsvError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/traj.csv:1:1: error: cannot open the file, expected a readable CSV");
  }
}
