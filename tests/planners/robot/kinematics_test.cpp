#include <gtest/gtest.h>

#include <cmath>

#include "planners/robot/body.hpp"
#include "planners/robot/kinematics.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/rng.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace footlab::planners::robot {
namespace {

LegAngles random_leg(const Robot& r, Side side, support::Rng& rng) {
  LegAngles q;
  for (int j = 0; j < kLegJoints; ++j)
    q[j] = rng.uniform(r.limits.lower[joint_index(side, j)], r.limits.upper[joint_index(side, j)]);
  return q;
}

Pose random_waist(support::Rng& rng) {
  return {rot_z(rng.uniform(-3, 3)) * rot_y(rng.uniform(-0.3, 0.3)) * rot_x(rng.uniform(-0.3, 0.3)),
          {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.4, 0.9)}};
}

// Reachable poses: FK of random joint vectors within the limits (knee > 0, hip above ankle).
TEST(LegKinematics, ForwardOfInverseIsIdentityOnRandomReachablePoses) {
  const Robot& r = default_robot();
  support::Rng rng(7);
  int tested = 0, skipped = 0;
  double worst = 0;
  while (tested < 100000) {
    const Side side = rng.coin(0.5) ? Side::left : Side::right;
    const Pose waist = random_waist(rng);
    LegAngles q = random_leg(r, side, rng);
    if (std::abs(q[1]) > 1.4) continue;
    const Pose target = foot_pose(r, side, waist, q);
    const auto ik = leg_ik(r, side, waist, target);
    if (!ik) {  // only the ankle-above-hip configurations are outside the solver's domain
      const Eigen::Vector3d ankle = target.apply({0, 0, r.legs.ankle_height});
      EXPECT_LE((target.R.transpose() * (hip_position(r, side, waist) - ankle)).z(), 0);
      ++skipped;
      continue;
    }
    worst = std::max(worst, pose_distance(foot_pose(r, side, waist, *ik), target));
    ++tested;
  }
  EXPECT_LT(worst, 1e-9) << "tested " << tested << ", skipped " << skipped;
  EXPECT_LT(skipped, tested / 5);
}

// The pattern generator's case (§4.2): horizontal waist, flat foot, in the sampled batch form.
TEST(LegKinematics, FlatIkInvertsForwardOnRandomFlatPosesAndAgreesWithTheGeneralIk) {
  const Robot& r = default_robot();
  support::Rng rng(8);
  const std::size_t n = 100000;
  std::vector<YawPose> waists, feet;
  std::vector<Side> sides;
  while (waists.size() < n) {
    const Side side = rng.coin(0.5) ? Side::left : Side::right;
    // Yaws over several turns: q0 is wrapped to [-pi, pi].
    const YawPose waist = YawPose::at(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.45, 0.75), rng.uniform(-9, 9));
    const double foot_yaw = waist.yaw + rng.uniform(-0.8, 0.8);
    const YawPose foot = YawPose::at(waist.p.x() + rng.uniform(-0.35, 0.35), waist.p.y() + rng.uniform(-0.35, 0.35),
                                     rng.uniform(0, 0.2), foot_yaw);
    waists.push_back(waist), feet.push_back(foot), sides.push_back(side);
  }
  int reachable = 0;
  double worst_fk = 0, worst_agreement = 0;
  for (Side side : {Side::left, Side::right}) {
    std::vector<YawPose> w, f;
    for (std::size_t i = 0; i < n; ++i)
      if (sides[i] == side) w.push_back(waists[i]), f.push_back(feet[i]);
    std::vector<std::optional<LegAngles>> q(w.size()), baseline(w.size());
    flat_leg_ik(r, side, w, f, q);
    // The AVX2 code (where the CPU has it) and the x86-64 baseline code: the same bits.
    flat_leg_ik(r, side, w, f, baseline, Isa::baseline);
    EXPECT_EQ(q, baseline) << (has_avx2() ? "AVX2" : "no AVX2: baseline twice");
    for (std::size_t i = 0; i < w.size(); ++i) {
      const auto general = leg_ik(r, side, w[i].pose(), f[i].pose());
      ASSERT_EQ(q[i].has_value(), general.has_value()) << "pose " << i;
      if (!q[i]) continue;
      ++reachable;
      worst_fk = std::max(worst_fk, pose_distance(foot_pose(r, side, w[i].pose(), *q[i]), f[i].pose()));
      for (int j = 0; j < kLegJoints; ++j) worst_agreement = std::max(worst_agreement, std::abs((*q[i])[j] - (*general)[j]));
      EXPECT_EQ(*flat_leg_ik(r, side, w[i], f[i]), *q[i]);  // one pose or many: the same angles
    }
  }
  EXPECT_LT(worst_fk, 1e-9);
  EXPECT_LT(worst_agreement, 1e-12);
  EXPECT_GT(reachable, static_cast<int>(n) / 2);
}

TEST(LegKinematics, RecoversTheJointAnglesOfABentKnee) {
  const Robot& r = default_robot();
  const Pose waist = yaw_pose(0.1, -0.2, 0.65, 0.3);
  const LegAngles q = {0.2, 0.1, -0.5, 1.0, -0.4, -0.05};
  const auto ik = leg_ik(r, Side::left, waist, foot_pose(r, Side::left, waist, q));
  ASSERT_TRUE(ik);
  for (int j = 0; j < kLegJoints; ++j) EXPECT_NEAR((*ik)[j], q[j], 1e-9) << "joint " << j;
}

TEST(LegKinematics, OutOfReachIsReported) {
  const Robot& r = default_robot();
  const Pose waist = yaw_pose(0, 0, 0.65, 0);
  EXPECT_FALSE(leg_ik(r, Side::left, waist, yaw_pose(0.7, 0.1, 0, 0)));
  EXPECT_FALSE(leg_ik(r, Side::left, waist, yaw_pose(0, 0.06, 0.6, 0)));  // ankle above the hip
}

TEST(LegKinematics, NumericBaselineAgreesWithAnalytic) {
  const Robot& r = default_robot();
  const Pose waist = yaw_pose(0, 0, r.gait.waist_height, 0);
  const Pose target = yaw_pose(0.12, -0.15, 0.05, -0.2);
  const auto analytic = leg_ik(r, Side::right, waist, target);
  ASSERT_TRUE(analytic);
  const auto numeric = numeric_leg_ik(r, Side::right, waist, target, {0, 0, -0.4, 0.8, -0.4, 0});
  ASSERT_TRUE(numeric);
  EXPECT_LT(pose_distance(foot_pose(r, Side::right, waist, *numeric), target), 1e-10);
  for (int j = 0; j < kLegJoints; ++j) EXPECT_NEAR((*numeric)[j], (*analytic)[j], 1e-8);
}

TEST(Body, RightLimitsMirrorLeft) {
  const Robot& r = default_robot();
  EXPECT_DOUBLE_EQ(r.limits.lower[joint_index(Side::right, 1)], -r.limits.upper[joint_index(Side::left, 1)]);
  EXPECT_DOUBLE_EQ(r.limits.lower[joint_index(Side::right, 3)], r.limits.lower[joint_index(Side::left, 3)]);
}

TEST(Body, SelfCollisionSeparatesTheFeetAndDetectsOverlap) {
  const Robot& r = default_robot();
  const SelfCollision sc(r);
  EXPECT_EQ(sc.pairs().size(), 15u);  // 21 pairs of 7 links minus 6 adjacent ones
  const Pose waist = yaw_pose(0, 0, r.gait.waist_height, 0);
  auto stance = [&](double half_width) {
    JointVector q{};
    for (Side s : {Side::left, Side::right}) {
      const auto leg = leg_ik(r, s, waist, yaw_pose(0, lateral_sign(s) * half_width, 0, 0));
      EXPECT_TRUE(leg);
      set_leg_angles(q, s, *leg);
    }
    return body_frames(r, waist, q);
  };
  const BodyFrames wide = stance(0.095), narrow = stance(0.05);
  EXPECT_GT(sc.min_distance(wide), 0.0);
  EXPECT_NEAR(sc.pair_distance(wide, right_foot, left_foot), 0.19 - r.foot_box.size.y(), 1e-6);
  EXPECT_LE(sc.min_distance(narrow), 0.0);
  // The bound prunes without changing a minimum below it.
  EXPECT_DOUBLE_EQ(sc.min_distance(wide, 1.0), sc.min_distance(wide));
}

TEST(RobotFile, RejectsAWrongJointOrderNamingTheFileAndField) {
  std::stringstream text;
  text << std::ifstream(default_robot_path()).rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("name: hip_roll"), 14, "name: hip_rool");
  const auto path = std::filesystem::temp_directory_path() / "footlab_robot_typo.yaml";
  support::write_file_atomic(path, yaml);
  try {
    load_robot(path);
    FAIL() << "accepted a misnamed joint";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("footlab_robot_typo.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("joints"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(RobotFile, GaitClearanceAndShiftGapAreCheckedAndOptional) {
  std::stringstream text;
  text << std::ifstream(default_robot_path()).rdbuf();
  const std::string yaml = text.str();
  const Robot& r = default_robot();
  EXPECT_DOUBLE_EQ(r.gait.h_clear, 0.05);
  EXPECT_LE(r.gait.min_shift_gap, 2 * r.gait.t1);
  const auto path = std::filesystem::temp_directory_path() / "footlab_robot_gait.yaml";
  auto expect_error = [&](const std::string& from, const std::string& to, const std::string& field) {
    std::string bad = yaml;
    bad.replace(bad.find(from), from.size(), to);
    support::write_file_atomic(path, bad);
    try {
      load_robot(path);
      ADD_FAILURE() << "accepted " << to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  expect_error("h_clear: 0.05", "h_clear: 0.12", "h_clear");               // above via_z
  expect_error("min_zmp_shift_gap: 0.8", "min_zmp_shift_gap: 1.5", "min_zmp_shift_gap");  // beyond 2 t1
  expect_error("swing_heights: [0.10, 0.15, 0.20]", "swing_heights: [0.15, 0.20]", "swing_heights");  // no via_z
  expect_error("swing_heights: [0.10, 0.15, 0.20]", "swing_heights: [0.10, 0.20, 0.15]", "swing_heights");
  expect_error("swing_heights: [0.10, 0.15, 0.20]", "swing_heights: [0.04, 0.10]", "swing_heights");  // below h_clear
  // A waist that moves vertically needs the shifts of two transitions apart (gap >= t1).
  expect_error("min_zmp_shift_gap: 0.8", "min_zmp_shift_gap: 0.5", "max_waist_drop");
  expect_error("knee_min_deg: 20", "knee_min_deg: 95", "knee_min_deg");
  // Without the optional keys: the defaults.
  std::string minimal = yaml;
  for (const char* key : {"  h_clear:", "  rise_fraction:", "  min_zmp_shift_gap:", "  zmp_margin:", "  swing_heights:",
                          "  knee_min_deg:", "  max_waist_drop:"}) {
    const std::size_t a = minimal.find(key);
    minimal.erase(a, minimal.find('\n', a) + 1 - a);  // the line (a comment line after it stays)
  }
  support::write_file_atomic(path, minimal);
  const Robot m = load_robot(path);
  EXPECT_DOUBLE_EQ(m.gait.h_clear, 0.05);
  EXPECT_DOUBLE_EQ(m.gait.rise_fraction, 1.0);
  EXPECT_DOUBLE_EQ(m.gait.zmp_margin, 0.01);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace footlab::planners::robot
