#include <gtest/gtest.h>

#include <cmath>

#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/sequence.hpp"
#include "planners/wpg/zmp_check.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

TEST(Sequence, RawIsTheConcatenation) {  // g^1_0(f1) + g^2_0(f2)
  const Sequence seq = make_walk(R(), Side::left, {{0.2, -0.19, 0.1}, {0.15, 0.19, 0}});
  ASSERT_EQ(seq.size(), 4u);
  EXPECT_DOUBLE_EQ(seq.duration(), 4 * R().gait.T);
  for (std::size_t k = 0; k < 4; ++k)
    for (double t = 0; t < R().gait.T; t += 0.05) {
      const State a = seq.at(seq.start(k) + t), b = seq.half_step(k).at(t);
      EXPECT_NEAR((a.com - b.com).norm(), 0, 1e-13);
      EXPECT_NEAR((a.foot[0] - b.foot[0]).norm() + (a.foot[1] - b.foot[1]).norm(), 0, 1e-13);
    }
}

TEST(Sequence, OverlapOperatorsOfEq_4_21_4_22) {
  const HalfStep up(R(), HalfStepKind::upward, Side::left, {0, 0, 0}, {-0.2, -0.19, 0});
  const HalfStep down(R(), HalfStepKind::downward, Side::left, {0, 0, 0}, {0.2, -0.19, 0});
  Sequence seq({up, down});
  const double T = R().gait.T, D = 0.3;
  seq.set_overlap(0, D);
  EXPECT_DOUBLE_EQ(seq.duration(), 2 * T - D);
  for (double t = 0; t <= 2 * T - D; t += 0.01) {
    const double g1 = up.at(std::min(t, T)).com.y();
    const double g2 = t < T - D ? 0.0 : down.at(t - T + D).com.y() - down.at(0).com.y();
    EXPECT_NEAR(seq.at(t).com.y(), g1 + g2, 1e-14) << t;
  }
}

TEST(Sequence, ZmpIdentity_4_23_HoldsOnRandomSmoothedWalks) {
  support::Rng rng(5);
  const Pendulum p{R().gait.z_c, R().gait.g};
  const robot::Robot constant = constant_waist(R());  // (4.23)'s premise: one pendulum height
  for (int i = 0; i < 4; ++i) {
    Sequence seq = make_walk(constant, Side::right, random_steps(rng, Side::right, 3));
    randomise_overlaps(rng, seq);
    // At rest: the central stencil holds everywhere, junctions included.
    const ZmpIdentityCheck c = check_zmp_identity(seq, p, 0.0002, false);
    EXPECT_LT(c.max_analytic_error, 1e-12);
    EXPECT_LT(c.max_fd_error, 1e-6);
    EXPECT_LT(c.max_velocity_jump, 1e-7);  // x'' times the 2e-9 s it straddles
  }
}

TEST(Sequence, ThesisFormZmpIdentityHoldsOnlyBetweenItsVelocityJumps) {
  support::Rng rng(5);
  const Pendulum p{R().gait.z_c, R().gait.g};
  const robot::Robot constant = constant_waist(R());
  for (int i = 0; i < 4; ++i) {
    Sequence seq = make_walk(constant, Side::right, random_steps(rng, Side::right, 3), BoundarySolve::closed_form);
    randomise_overlaps(rng, seq);
    const ZmpIdentityCheck c = check_zmp_identity(seq, p, 0.0002);
    EXPECT_LT(c.max_analytic_error, 1e-12);
    EXPECT_LT(c.max_fd_error, 1e-6);
    EXPECT_GT(c.one_sided, 0u);
    // Central stencils across the velocity jumps do not see Z: the check is able to fail.
    EXPECT_GT(check_zmp_identity(seq, p, 0.0002, false).max_fd_error, 1e-4);
  }
}

TEST(Sequence, WalkLandsEveryFootWhereTheStepsSay) {
  const std::vector<Placement> steps = {{0.2, -0.19, 0.2}, {0.1, 0.25, -0.1}, {0.0, -0.3, 0}};
  const Sequence seq = make_walk(R(), Side::left, steps);
  Placement support{0, 0, 0};
  Side side = Side::left;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Placement landed = compose(support, steps[i]);
    const Eigen::Vector4d f = seq.at(seq.start(2 * i + 1)).foot[static_cast<int>(robot::other(side))];
    EXPECT_NEAR(f[0], landed.x, 1e-12);
    EXPECT_NEAR(f[1], landed.y, 1e-12);
    EXPECT_NEAR(f[2], 0, 1e-15);
    EXPECT_NEAR(f[3], landed.yaw, 1e-12);
    support = landed;
    side = robot::other(side);
  }
}

}  // namespace
}  // namespace footlab::planners::wpg
