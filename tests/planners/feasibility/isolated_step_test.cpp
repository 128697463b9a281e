#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planners/feasibility/parameter_space.hpp"

namespace footlab::planners::feasibility {
namespace {

const robot::Robot& R() { return robot::default_robot(); }
const StepEvaluator& E() {
  static const StepEvaluator e(R());
  return e;
}

TEST(IsolatedStep, StartsAndEndsAtRestBetweenTheFeetWithTheWaistTurning) {
  const StepGeometry step{{-0.05, 0.2, 0.05}, {0.15, 0.22, -0.08}};
  const preview::PreviewWalk w = E().walk(step);
  ASSERT_TRUE(w.all_reachable);
  const wpg::State& first = w.samples.front().state;
  const wpg::State& last = w.samples.back().state;
  constexpr int right = 0, left = 1;
  EXPECT_EQ(first.foot[right], Eigen::Vector4d(0, 0, 0, 0));  // the stable foot at the origin
  EXPECT_EQ(first.foot[left], Eigen::Vector4d(-0.05, 0.2, 0, 0.05));
  EXPECT_EQ(last.foot[left], Eigen::Vector4d(0.15, 0.22, 0, -0.08));
  EXPECT_EQ(first.com, Eigen::Vector2d(-0.025, 0.1));
  EXPECT_EQ(first.com_velocity.norm(), 0.0);
  // At rest at the end within the stated tolerance: 2 mm and 1 cm/s after the 1 s final hold.
  EXPECT_LT((last.com - Eigen::Vector2d(0.075, 0.11)).norm(), 2e-3);
  EXPECT_LT(last.com_velocity.norm(), 1e-2);
  EXPECT_EQ(first.waist_yaw, 0.0);          // the stable foot's orientation
  EXPECT_EQ(last.waist_yaw, -0.08);         // the final swing foot's
  for (const wpg::Sample& s : w.samples) EXPECT_EQ(s.state.foot[right], Eigen::Vector4d(0, 0, 0, 0));
}

TEST(IsolatedStep, FSigmaIsTheMinimumOfItsFourTerms) {
  const wpg::Feasibility in_place = E().evaluate({{0, 0.19, 0}, {0, 0.19, 0}});
  EXPECT_TRUE(in_place.reachable);
  EXPECT_GT(in_place.f_sigma, 0);
  EXPECT_EQ(in_place.f_sigma, std::min({in_place.sc_term, in_place.jl_term, in_place.zd_term, in_place.vz_term}));
  // A long diagonal step overloads the ZMP deviation.
  const wpg::Feasibility long_step = E().evaluate({{-0.25, 0.29, 0}, {0.25, 0.29, 0}});
  EXPECT_LT(long_step.f_sigma, 0);
  // Out of the legs' reach: -inf, and sign -1 for Algorithm 1.
  const wpg::Feasibility far = E().evaluate({{0, 0.19, 0}, {0.9, 0.19, 0}});
  EXPECT_FALSE(far.reachable);
  EXPECT_EQ(far.f_sigma, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(sign_of(far.f_sigma), -1.0);
}

TEST(ParameterSpace, TheBoxContainsTheIssuesMinimum) {
  const approx::Box b = parameter_box();
  ASSERT_EQ(b.dimension(), 4u);
  for (int i : {0, 2}) EXPECT_TRUE(b.lo[i] <= -0.25 && b.hi[i] >= 0.25);
  for (int i : {1, 3}) EXPECT_TRUE(b.lo[i] <= 0.16 && b.hi[i] >= 0.29 && b.lo[i] > 0);
}

}  // namespace
}  // namespace footlab::planners::feasibility
