#include <gtest/gtest.h>

#include <cmath>

#include "planners/wpg/half_step.hpp"
#include "planners/wpg/random_walk.hpp"
#include "support/rng.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }
Pendulum pendulum() { return {R().gait.z_c, R().gait.g}; }

TEST(ComAxis, ClosedFormMeetsBothBoundaryConditionsExactly) {  // eqs. 4.11-4.14
  const CubicShift z{0.1, 0.0, R().gait.t1, R().gait.t2()};
  const ComAxis c = ComAxis::closed_form(pendulum(), z, R().gait.T);
  EXPECT_DOUBLE_EQ(c.com(0).v, 0.1);
  EXPECT_NEAR(c.com(R().gait.T).v, 0.0, 1e-13);
}

TEST(ComAxis, ClosedFormAndDichotomyAgreeTo1e12) {
  support::Rng rng(3);
  for (int i = 0; i < 300; ++i) {
    const double a = rng.uniform(-0.3, 0.3), b = rng.uniform(-0.3, 0.3);
    const double T = rng.uniform(0.6, 1.6), t1 = rng.uniform(0.1, 0.45) * T;
    const CubicShift z{a, b, t1, T - t1};
    const ComAxis c = ComAxis::closed_form(pendulum(), z, T);
    int iterations = 0;
    const ComAxis d = ComAxis::dichotomy(pendulum(), z, T, &iterations);
    EXPECT_NEAR(c.initial_velocity(), d.initial_velocity(), 1e-12);
    for (double t = 0; t <= T; t += T / 50) EXPECT_NEAR(c.com(t).v, d.com(t).v, 1e-12);
    EXPECT_NEAR(d.com(T).v, b, 1e-12);
    EXPECT_GT(iterations, 30);
  }
}

TEST(ComAxis, SatisfiesThePendulumEquationAndIsC2) {  // (4.1) with (4.4) on each phase
  const CubicShift z{0.0, -0.12, 0.35, 0.65};
  const ComAxis c = ComAxis::closed_form(pendulum(), z, 1.0);
  const double w2 = pendulum().g / pendulum().z_c;
  for (double t = 0.001; t < 1; t += 0.0123) EXPECT_NEAR(c.com(t).v - c.com(t).dd / w2, c.zmp(t).v, 1e-14);
  for (double t : {0.35, 0.65}) {
    const Jet a = c.com(t - 1e-10), b = c.com(t + 1e-10);
    EXPECT_NEAR(a.v, b.v, 1e-10);
    EXPECT_NEAR(a.d, b.d, 1e-9);
    EXPECT_NEAR(a.dd, b.dd, 1e-8);
  }
  // Monotone CoM for one ZMP shift (§4.2.1).
  for (double t = 0; t < 1; t += 0.01) EXPECT_LE(c.com(t + 0.01).v, c.com(t).v + 1e-15);
}

TEST(ComAxis, WrongInitialVelocityMissesTheEnd) {
  const CubicShift z{0.1, 0.0, 0.35, 0.65};
  const ComAxis c = ComAxis::closed_form(pendulum(), z, 1.0);
  const ComAxis off(pendulum(), z, 1.0, c.initial_velocity() + 0.01);
  EXPECT_GT(std::abs(off.com(1.0).v), 1e-3);
}

TEST(HalfStep, UpwardEndsInTheViaPointPosture) {
  const HalfStep h(R(), HalfStepKind::upward, Side::right, {0.5, 0.2, 0.3}, {0.1, 0.2, 0.1});
  const State s0 = h.at(0), sT = h.at(h.duration());
  const Placement via = compose({0.5, 0.2, 0.3}, {0, R().gait.via_y, 0});
  const Eigen::Vector4d& left = sT.foot[static_cast<int>(Side::left)];
  EXPECT_NEAR(left[0], via.x, 1e-15);
  EXPECT_NEAR(left[1], via.y, 1e-15);
  EXPECT_NEAR(left[2], R().gait.via_z, 1e-15);
  EXPECT_NEAR(left[3], 0.3, 1e-15);
  const Placement start = compose({0.5, 0.2, 0.3}, {0.1, 0.2, 0.1});
  EXPECT_NEAR(s0.com.x(), (0.5 + start.x) / 2, 1e-15);  // CoM(0) = ZMP(0) = midpoint (4.11)
  EXPECT_NEAR(sT.com.x(), 0.5, 1e-15);                  // CoM(T) = support centre (4.13)
  EXPECT_NEAR(sT.com.y(), 0.2, 1e-15);
  EXPECT_DOUBLE_EQ(sT.waist_yaw, 0.3);
  // The swing foot stays on the ground until the ZMP shift ends (t2), then leaves it
  // vertically: no horizontal motion or turn until it is h_clear high, then it moves.
  const int sw = static_cast<int>(Side::left);
  EXPECT_EQ(h.at(R().gait.t2()).foot[sw][2], 0.0);
  EXPECT_GT(h.at(R().gait.t2() + 0.01).foot[sw][2], 0);
  for (double t = R().gait.t2(); t < h.duration(); t += 0.001) {
    const Eigen::Vector4d f = h.at(t).foot[sw];
    if (f[2] >= R().gait.h_clear) continue;
    EXPECT_NEAR(f[0], start.x, 1e-15) << t;
    EXPECT_NEAR(f[1], start.y, 1e-15) << t;
    EXPECT_NEAR(f[3], start.yaw, 1e-15) << t;
  }
  EXPECT_GT(std::abs(h.at(h.horizontal_begin() + 0.01).foot[sw][0] - start.x), 0);
  EXPECT_NEAR(h.at(h.horizontal_begin()).foot[sw][2], R().gait.h_clear, 1e-12);
}

TEST(OperatorF, InverseProfile) {
  for (double c = 0; c <= 1; c += 1.0 / 64) EXPECT_NEAR(smooth_profile(inverse_smooth_profile(c)).v, c, 1e-14) << c;
}

TEST(ComAxis, AtRestIsExactlyThePendulumAndC3) {  // lipm.hpp: x = a + (b - a) S(u), p = Z(x)
  const CubicShift z{0.1, -0.05, R().gait.t1, R().gait.t2()};
  const ComAxis c = ComAxis::at_rest(pendulum(), z, R().gait.T);
  const double w2 = pendulum().g / pendulum().z_c;
  EXPECT_EQ(c.com(0).v, 0.1);
  EXPECT_EQ(c.com(R().gait.T).v, -0.05);
  EXPECT_EQ(c.initial_velocity(), 0.0);
  EXPECT_EQ(c.final_velocity(), 0.0);
  for (double t = 0; t <= R().gait.T; t += 0.0123) {
    EXPECT_NEAR(c.com(t).v - c.com(t).dd / w2, c.zmp(t).v, 1e-15);
    // Derivatives against central differences.
    const double h = 1e-5;
    EXPECT_NEAR(c.com(t).d, (c.com(t + h).v - c.com(t - h).v) / (2 * h), 1e-8);
    EXPECT_NEAR(c.zmp(t).d, (c.zmp(t + h).v - c.zmp(t - h).v) / (2 * h), 1e-7);
  }
  // C^3 across t1 and t2 (S''' = 0 there): the ZMP is C^1.
  for (double t : {R().gait.t1, R().gait.t2()}) {
    EXPECT_NEAR(c.com(t + 1e-9).d, 0, 1e-12);
    EXPECT_NEAR(c.com(t + 1e-9).dd, 0, 1e-8);
    EXPECT_NEAR(c.zmp(t + 1e-9).d, 0, 1e-7);
  }
}

TEST(HalfStep, DownwardIsTheTimeReverseOfTheMatchingUpward) {  // with F's symmetry (4.29)
  const Placement g{0.2, -0.2, 0.4};
  const HalfStep up(R(), HalfStepKind::upward, Side::left, {0, 0, 0}, g);
  const HalfStep down(R(), HalfStepKind::downward, Side::left, {0, 0, 0}, g);
  const double T = up.duration();
  for (double t = 0; t <= T; t += 0.01) {
    const State a = up.at(t), b = down.at(T - t);
    EXPECT_NEAR(a.com.x(), b.com.x(), 1e-12);
    EXPECT_NEAR(a.foot[0][2], b.foot[0][2], 1e-12);
    EXPECT_NEAR(a.foot[0][1], b.foot[0][1], 1e-12);
    EXPECT_NEAR(a.waist_yaw, b.waist_yaw, 1e-12);
  }
}

TEST(HalfStep, WaistYawIsTheMeanOfTheFeetYaws) {  // §4.3.1's convention
  const int left = static_cast<int>(Side::left), right = static_cast<int>(Side::right);
  for (HalfStepKind kind : {HalfStepKind::upward, HalfStepKind::downward})
    for (double turn : {-0.5, 0.3}) {
      const HalfStep h(R(), kind, Side::left, {0.1, 0.2, 0.3}, {0.15, -0.21, turn});
      for (double t = 0; t <= h.duration(); t += 0.005) {
        const State s = h.at(t);
        EXPECT_NEAR(s.waist_yaw, (s.foot[left][3] + s.foot[right][3]) / 2, 1e-12) << t;
      }
    }
}

}  // namespace
}  // namespace footlab::planners::wpg
