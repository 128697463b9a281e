// Theorem 4.3.2 (4.55) and the Table 4.1 grid search.
#include <cmath>

#include <gtest/gtest.h>

#include "bounds/covering.hpp"
#include "support/error.hpp"

namespace footlab::bounds {
namespace {

TEST(HausdorffBound, HandComputedPoint) {
  // dx = 0.03, dy = 0.04: sqrt(dx^2 + dy^2) = 0.05; dtheta = 0.1: Omega = 2 sin(0.025) 0.5 = 0.0249973959;
  // (4.55) = 0.025 + Omega + B(0.05 + Omega, 0.05) with B the proof variant at (0.0749973959, 0.05).
  const LegBoundModel m(Parameters{}, Variant::proof);
  const HausdorffBound h = hausdorff_bound(m, 0.03, 0.04, 0.1);
  ASSERT_TRUE(h.valid());
  EXPECT_NEAR(h.com_shift, 0.025, 1e-15);
  EXPECT_NEAR(h.omega, 2 * std::sin(0.025) * 0.5, 1e-15);
  EXPECT_NEAR(h.leg_dL, 0.07499739591471233, 1e-15);
  EXPECT_NEAR(h.leg_dtheta, 0.05, 1e-15);
  EXPECT_NEAR(h.bound, 0.025 + h.omega + leg_bound(m, h.leg_dL, 0.05).bound, 1e-15);
  EXPECT_NEAR(h.bound, 0.42402488596969157, 1e-13);  // computed independently with the trigonometric formulas
  EXPECT_EQ(hausdorff_bound_value(m, 0.03, 0.04, 0.1), h.bound);
}

TEST(HausdorffBound, MonotoneAndVanishing) {
  Parameters p;
  p.lambda_max = 0.9 * kPi;
  for (Variant v : {Variant::proof, Variant::printed}) {
    const LegBoundModel m(p, v);
    EXPECT_EQ(hausdorff_bound_value(m, 0, 0, 0), 0);
    EXPECT_LT(hausdorff_bound_value(m, 1e-10, 1e-10, 1e-10), 1e-8);
    for (int axis = 0; axis < 3; ++axis) {
      double previous = -1;
      for (int k = 0; k <= 100; ++k) {
        double d[3] = {0.02, 0.01, 0.05};
        d[axis] = (axis == 2 ? 0.5 : 0.1) * k / 100.0;
        const double value = hausdorff_bound_value(m, d[0], d[1], d[2]);
        EXPECT_GE(value, previous) << "axis " << axis << " k " << k;
        previous = value;
      }
    }
  }
}

TEST(HausdorffBound, InvalidIsInfinite) {
  const LegBoundModel m(Parameters{}, Variant::proof);
  EXPECT_FALSE(hausdorff_bound(m, 0.3, 0, 0).valid());  // leg_dL = 0.3 + 0: (E.8) fails
  EXPECT_TRUE(std::isinf(hausdorff_bound_value(m, 0.3, 0, 0)));
}

TEST(Covering, OffsetsFollowTheConvention) {
  const CoveringProblem half(Parameters{}, Variant::proof, Convention::half);
  const CoveringProblem full(Parameters{}, Variant::proof, Convention::full);
  EXPECT_DOUBLE_EQ(half.offset(0.6, 10), 0.03);
  EXPECT_DOUBLE_EQ(full.offset(0.6, 10), 0.06);
  const GridShape g{10, 5, 8};
  EXPECT_DOUBLE_EQ(half.margin(g), hausdorff_bound_value(half.model, 0.03, 0.03, kPi / 3 / 16));
}

TEST(Covering, SearchMatchesBruteForce) {
  for (double lambda_max : {kPi / 3, 0.95 * kPi})
    for (Convention c : {Convention::half, Convention::full})
      for (Variant v : {Variant::proof, Variant::printed}) {
        Parameters p;
        p.lambda_max = lambda_max;
        const CoveringProblem problem(p, v, c);
        for (std::int64_t n : {1, 2, 7, 30, 64, 100, 211, 500, 999, 1500}) {
          const CoveringResult fast = best_covering(problem, n);
          const CoveringResult slow = best_covering_brute_force(problem, n);
          ASSERT_EQ(fast.found, slow.found) << n;
          if (!fast.found) continue;
          EXPECT_EQ(fast.margin, slow.margin) << n << " " << to_string(c) << " " << to_string(v);
          EXPECT_LE(fast.shape.points(), n);
          EXPECT_EQ(problem.margin(fast.shape), fast.margin);
          EXPECT_LT(fast.shapes_evaluated, slow.shapes_evaluated);
        }
      }
}

TEST(Covering, SmallBudgetsHaveNoValidShape) {
  // With 7 points the offsets are too large for the assumptions of the proof (E.7/E.8).
  const CoveringProblem problem(Parameters{}, Variant::proof, Convention::full);
  EXPECT_FALSE(best_covering(problem, 7).found);
  EXPECT_THROW(best_covering(problem, 0), InputError);
}

TEST(Covering, FewestPointsIsTheThreshold) {
  Parameters p;
  p.lambda_max = 0.95 * kPi;
  const CoveringProblem problem(p, Variant::proof, Convention::full);
  for (double margin : {0.8, 0.5, 0.3}) {
    const MarginResult m = fewest_points(problem, margin, 1000000);
    ASSERT_TRUE(m.found);
    EXPECT_LE(m.covering.margin, margin);
    const CoveringResult below = best_covering(problem, m.points - 1);
    EXPECT_TRUE(!below.found || below.margin > margin) << margin;
  }
  EXPECT_FALSE(fewest_points(problem, 1e-4, 1000).found);
  EXPECT_THROW(fewest_points(problem, -1, 1000), InputError);
}

}  // namespace
}  // namespace footlab::bounds
