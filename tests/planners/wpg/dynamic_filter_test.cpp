// The dynamic filter (planners/wpg/dynamic_filter.hpp): the waist moved so that the multibody
// ZMP of the point masses follows the pendulum's, the motion still at rest at its ends, the feet
// where they were, and §5.1.1's criterion kept.
#include <gtest/gtest.h>

#include <algorithm>

#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/robot/kinematics.hpp"
#include "planners/wpg/transition_model.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

std::vector<Sample> transition_samples(const Placement& step) {
  const Sequence seq = make_walk(R(), Side::left, {step});
  return sample(R(), seq, R().gait.sample_dt);
}

double max_deviation(const std::vector<Sample>& s) {
  const std::vector<Eigen::Vector2d> zmp = multibody_zmp(R(), s);
  double d = 0;
  for (std::size_t i = 0; i < s.size(); ++i) d = std::max(d, (zmp[i] - s[i].state.zmp).norm());
  return d;
}

// The horizontal centre of the point masses of sample s.
Eigen::Vector2d mass_centre(const Sample& s) {
  const robot::MassPoints m = robot::mass_points(R(), robot::body_frames(R(), waist_pose(R(), s.state), s.q));
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  double total = 0;
  for (int k = 0; k < robot::kLinks; ++k) sum += m.mass[k] * m.position[k], total += m.mass[k];
  return (sum / total).head<2>();
}

TEST(DynamicFilter, PutsTheMultibodyZmpOnThePendulumsOnAShortStep) {
  const robot::SelfCollision collision(R());
  std::vector<Sample> s = transition_samples({0.20, -0.22, 0});
  const std::vector<Sample> given = s;
  ASSERT_GT(max_deviation(s), 0.045);  // the legs' mass and the swing leg's acceleration
  const DynamicFilterReport report = filter_waist(R(), collision, s);
  EXPECT_EQ(report.scale, 1.0);
  EXPECT_LT(report.deviation_after, 0.002);
  EXPECT_NEAR(max_deviation(s), report.deviation_after, 1e-12);
  EXPECT_GT(report.max_offset, 0.02);
  // Only the waist moved: the pendulum, its ZMP and the feet are those given, bit for bit.
  for (std::size_t i = 0; i < s.size(); ++i) {
    EXPECT_EQ(s[i].state.com, given[i].state.com);
    EXPECT_EQ(s[i].state.zmp, given[i].state.zmp);
    EXPECT_EQ(s[i].state.foot[0], given[i].state.foot[0]);
    EXPECT_EQ(s[i].state.foot[1], given[i].state.foot[1]);
    EXPECT_EQ(s[i].state.waist_z, given[i].state.waist_z);
  }
  const Feasibility f = evaluate_feasibility(R(), collision, s);
  EXPECT_GE(f.f_sigma, 0);
  EXPECT_GT(f.zd_term, Margins{}.zd - 0.002);  // the ZMP's deviation is within 2 mm
}

// At rest at both ends, in static balance: the multibody CoM above the pendulum's, which takes a
// waist offset (the raised swing leg and the legs' mass beside the waist).
TEST(DynamicFilter, EndsAtRestInStaticBalance) {
  const robot::SelfCollision collision(R());
  std::vector<Sample> s = transition_samples({0.10, -0.22, 0});
  ASSERT_EQ(filter_waist(R(), collision, s).scale, 1.0);
  const std::size_t n = s.size();
  EXPECT_EQ(s[0].state.waist_offset, s[1].state.waist_offset);
  EXPECT_EQ(s[n - 2].state.waist_offset, s[n - 1].state.waist_offset);
  const std::vector<Eigen::Vector2d> zmp = multibody_zmp(R(), s);
  for (std::size_t i : {std::size_t{0}, n - 1}) {
    EXPECT_GT(s[i].state.waist_offset.norm(), 0.01) << i;
    EXPECT_LT((zmp[i] - s[i].state.zmp).norm(), 5e-4) << i;
    // Static balance, up to the acceleration the finite differences see at the first sample.
    EXPECT_LT((mass_centre(s[i]) - s[i].state.com).norm(), 4e-3) << i;
  }
  // The waist moves smoothly: its offset's acceleration stays below 2 m/s^2.
  const double dt = R().gait.sample_dt;
  for (std::size_t i = 1; i + 2 < n; ++i) {
    const Eigen::Vector2d a =
        (s[i + 1].state.waist_offset - 2 * s[i].state.waist_offset + s[i - 1].state.waist_offset) / (dt * dt);
    ASSERT_LT(a.norm(), 2.0) << "t = " << s[i].t;
  }
}

// The longest straight stride: the legs cannot follow the whole correction (the waist would have
// to move back while the front foot lands), so the filter stops short; what it keeps still
// passes §5.1.1's criterion and lowers the deviation.
TEST(DynamicFilter, KeepsTheModelsCriterionOnTheLongestStride) {
  const robot::SelfCollision collision(R());
  std::vector<Sample> s = transition_samples({0.35, -0.22, 0});
  const Feasibility before = evaluate_feasibility(R(), collision, s);
  const DynamicFilterReport report = filter_waist(R(), collision, s);
  EXPECT_GT(report.scale, 0);
  EXPECT_LT(report.deviation_after, report.deviation_before - 0.01);
  EXPECT_TRUE(kinematic_summary(R(), collision, s, false).feasible());
  EXPECT_GT(evaluate_feasibility(R(), collision, s).f_sigma, before.f_sigma);
}

TEST(DynamicFilter, TheIkPlacesTheWaistAtTheCoMPlusItsOffset) {
  std::vector<Sample> s = transition_samples({0.10, -0.22, 0});
  s.resize(3);
  for (Sample& x : s) x.state.waist_offset = {0.012, -0.007};
  solve_ik(R(), s);
  for (const Sample& x : s) {
    ASSERT_TRUE(x.reachable);
    const robot::Pose waist = waist_pose(R(), x.state);
    EXPECT_NEAR(waist.p.x(), x.state.com.x() + 0.012, 1e-15);
    EXPECT_NEAR(waist.p.y(), x.state.com.y() - 0.007, 1e-15);
    for (Side side : {Side::left, Side::right}) {
      const robot::Pose foot = robot::foot_pose(R(), side, waist, robot::leg_angles(x.q, side));
      EXPECT_NEAR((foot.p - foot_pose(x.state, side).p).norm(), 0, 1e-9);
    }
  }
}

TEST(DynamicFilter, LeavesAMotionOutOfReachAsItIs) {
  const robot::SelfCollision collision(R());
  std::vector<Sample> s = transition_samples({0.10, -0.22, 0});
  s[10].reachable = false;
  const std::vector<Sample> given = s;
  EXPECT_EQ(filter_waist(R(), collision, s).scale, 0.0);
  for (std::size_t i = 0; i < s.size(); ++i) EXPECT_EQ(s[i].state.waist_offset, given[i].state.waist_offset);
}

}  // namespace
}  // namespace footlab::planners::wpg
