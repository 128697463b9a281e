#include <gtest/gtest.h>

#include <algorithm>

#include "planners/wpg/profile.hpp"
#include "support/rng.hpp"

namespace footlab::planners::wpg {
namespace {

TEST(OperatorF, BoundaryValuesAndZeroSpeedAndAcceleration) {  // §4.3.2: C^2, zero speed at 0 and T
  const SmoothRamp f{0.3, -0.1, 0.0, 0.8};
  EXPECT_DOUBLE_EQ(f.at(0).v, 0.3);
  EXPECT_DOUBLE_EQ(f.at(0.8).v, -0.1);
  for (double t : {0.0, 0.8}) {
    EXPECT_DOUBLE_EQ(f.at(t).d, 0);
    EXPECT_DOUBLE_EQ(f.at(t).dd, 0);
  }
}

TEST(OperatorF, IsC2AcrossItsKnots) {
  for (double u : {0.0, 1.0 / 3, 2.0 / 3, 1.0}) {
    const double e = 1e-9;
    const Jet a = smooth_profile(u - e), b = smooth_profile(u + e);
    EXPECT_NEAR(a.v, b.v, 1e-8);
    EXPECT_NEAR(a.d, b.d, 1e-7);
    EXPECT_NEAR(a.dd, b.dd, 1e-6) << "at u = " << u;
  }
}

TEST(OperatorF, DerivativesMatchFiniteDifferences) {
  const double h = 1e-5;
  for (double u = 0.01; u < 1; u += 0.037) {
    EXPECT_NEAR(smooth_profile(u).d, (smooth_profile(u + h).v - smooth_profile(u - h).v) / (2 * h), 1e-8);
    EXPECT_NEAR(smooth_profile(u).dd, (smooth_profile(u + h).d - smooth_profile(u - h).d) / (2 * h), 1e-6);
  }
}

TEST(OperatorF, Property_4_27_Linearity) {
  support::Rng rng(11);
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1), c = rng.uniform(-1, 1), d = rng.uniform(-1, 1);
    const double T = rng.uniform(0.2, 2), t = rng.uniform(0, T);
    const double lhs = (SmoothRamp{a + c, b + d, 0, T}).at(t).v;
    const double rhs = SmoothRamp{a, b, 0, T}.at(t).v + SmoothRamp{c, d, 0, T}.at(t).v;
    EXPECT_NEAR(lhs, rhs, 1e-14);
  }
}

TEST(OperatorF, Property_4_28_StaysBetweenItsEnds) {
  support::Rng rng(12);
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1), T = rng.uniform(0.2, 2);
    for (double t = 0; t <= T; t += T / 97) {
      const double v = (SmoothRamp{a, b, 0, T}).at(t).v;
      EXPECT_GE(v, std::min(a, b) - 1e-15);
      EXPECT_LE(v, std::max(a, b) + 1e-15);
    }
  }
}

TEST(OperatorF, Property_4_29_TimeReversalSwapsItsEnds) {
  support::Rng rng(13);
  for (int i = 0; i < 1000; ++i) {
    const double a = rng.uniform(-1, 1), b = rng.uniform(-1, 1), T = rng.uniform(0.2, 2), t = rng.uniform(0, T);
    EXPECT_NEAR((SmoothRamp{a, b, 0, T}.at(t).v), (SmoothRamp{b, a, 0, T}.at(T - t).v), 1e-14);
  }
}

TEST(OperatorF, PropertiesFailForANonSymmetricProfile) {
  // The test of (4.29) can fail: the cubic ZMP shift on an off-centre interval is not symmetric in [0, T].
  const CubicShift p{0.0, 1.0, 0.1, 0.5};
  EXPECT_GT(std::abs(p.at(0.2).v - (1.0 - p.at(1.0 - 0.2).v)), 0.1);
}

TEST(CubicShift, MeetsItsBoundaryConditions) {  // §4.2.1: p(t1) = a, p(t2) = b, p' = 0 at both
  const CubicShift p{0.1, -0.2, 0.35, 0.65};
  EXPECT_DOUBLE_EQ(p.polynomial(0.35).v, 0.1);
  EXPECT_NEAR(p.polynomial(0.65).v, -0.2, 1e-15);
  EXPECT_NEAR(p.polynomial(0.35).d, 0, 1e-15);
  EXPECT_NEAR(p.polynomial(0.65).d, 0, 1e-14);
  EXPECT_DOUBLE_EQ(p.at(0.1).v, 0.1);
  EXPECT_DOUBLE_EQ(p.at(0.9).v, -0.2);
}

}  // namespace
}  // namespace footlab::planners::wpg
