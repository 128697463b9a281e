#pragma once
// Reading a motion file (TRAJ.csv, RUN.csv, WALK.csv: the columns of wpg::trajectory_columns)
// back by column name, and the two properties every such file must have: its first sample's
// support foot where the motion starts, and legs that forward kinematics replays from the
// file's own columns (the floating base's waist_x, waist_y, waist_z, waist_theta and q0..q11).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/robot/kinematics.hpp"

namespace footlab::testing {

struct MotionFile {
  std::vector<std::string> columns;
  std::vector<std::vector<double>> rows;

  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return 0;
  }
  double at(std::size_t row, const std::string& name) const { return rows.at(row).at(column(name)); }
};

inline MotionFile read_motion_file(const std::filesystem::path& path) {
  MotionFile f;
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream s(line); std::getline(s, cell, ',');) f.columns.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream s(line); std::getline(s, cell, ',');) row.push_back(std::stod(cell));
    f.rows.push_back(row);
  }
  return f;
}

// The first sample's `support` foot is at (x, y) with yaw theta_deg.
inline void expect_first_support_at(const MotionFile& f, planners::robot::Side support, double x, double y,
                                    double theta_deg) {
  ASSERT_FALSE(f.rows.empty());
  const std::string p = support == planners::robot::Side::left ? "lf_" : "rf_";
  EXPECT_NEAR(f.at(0, p + "x"), x, 1e-9);
  EXPECT_NEAR(f.at(0, p + "y"), y, 1e-9);
  EXPECT_NEAR(std::remainder(f.at(0, p + "theta") - theta_deg * std::numbers::pi / 180, 2 * std::numbers::pi), 0, 1e-9);
}

// Forward kinematics from the waist columns and the joint angles gives both soles' columns, at
// every sample whose IK succeeded (all joint angles 0 marks a failed one).
inline void expect_legs_replay(const MotionFile& f, const planners::robot::Robot& robot) {
  using namespace planners::robot;
  const std::size_t q0 = f.column("q0");
  std::size_t replayed = 0;
  for (std::size_t i = 0; i < f.rows.size(); ++i) {
    JointVector q{};
    bool any = false;
    for (int j = 0; j < kJoints; ++j) {
      q[j] = f.rows[i][q0 + j];
      any = any || q[j] != 0;
    }
    if (!any) continue;
    const Pose waist = yaw_pose(f.at(i, "waist_x"), f.at(i, "waist_y"), f.at(i, "waist_z"), f.at(i, "waist_theta"));
    for (Side side : {Side::left, Side::right}) {
      const std::string p = side == Side::left ? "lf_" : "rf_";
      const Pose foot = foot_pose(robot, side, waist, leg_angles(q, side));
      ASSERT_NEAR(foot.p.x(), f.at(i, p + "x"), 1e-6) << "sample " << i << " " << p;
      ASSERT_NEAR(foot.p.y(), f.at(i, p + "y"), 1e-6) << "sample " << i << " " << p;
      ASSERT_NEAR(foot.p.z(), f.at(i, p + "z"), 1e-6) << "sample " << i << " " << p;
    }
    ++replayed;
  }
  EXPECT_GT(replayed, f.rows.size() / 2);
}

}  // namespace footlab::testing
