// Φ, E_L / E_R, step feasibility and the two conversions of Thm 6.2.1 / 6.5.1 on hand-made cases.
#include <cmath>

#include <gtest/gtest.h>

#include "geometry/environment.hpp"
#include "geometry/phi_convert.hpp"
#include "geometry/phi_instances.hpp"
#include "support/rng.hpp"

using namespace footlab;
using namespace footlab::geometry;

namespace {
const PhiParams kParams;  // r = 1, h = 3/10, d_F = 1/5
SteppingModel model(bool interior) { return claim_model(interior); }
Environment bar_environment() {
  // A thin bar across the corridor, to be stepped over.
  return environment_from_json(
      support::parse_json(R"({"start": [0, 0], "goal": [3, 0],
        "polygons": [[["1.0", "-0.6"], ["1.05", "-0.6"], ["1.05", "0.6"], ["1.0", "0.6"]]]})", "bar.json"),
      "bar.json");
}
}  // namespace

TEST(Phi, RegionsERAndELWithTheCorrectedSign) {
  FootPose left{{0, 0}, 0};
  EXPECT_TRUE(in_E_R(kParams, left, {0, -0.5}));
  EXPECT_FALSE(in_E_R(kParams, left, {0, -0.2}));   // inside the stripe of width h
  EXPECT_FALSE(in_E_R(kParams, left, {0, -1.2}));   // farther than r
  PhiParams quarter;
  quarter.h = Rational(1, 4);  // a boundary that doubles hit exactly
  EXPECT_TRUE(in_E_R(quarter, left, {0, -0.25}));         // on the boundary: closed set
  EXPECT_FALSE(in_E_R(quarter, left, {0, -0.25}, true));  // not in the interior (Def. 6.5.1)
  // Right foot facing +y: the left foot belongs on its left, i.e. at -x. The thesis's formula
  // for E_L (sin θ (x'-x) + cos θ (y'-y) >= h) would put it at +x.
  FootPose right{{0, 0}, M_PI / 2};
  EXPECT_TRUE(in_E_L(kParams, right, {-0.5, 0}));
  EXPECT_FALSE(in_E_L(kParams, right, {0.5, 0}));
}

TEST(Phi, PartsAndHomothety) {
  PhiConfig c{{0, 0}, 0, 0};
  EXPECT_TRUE(in_part(kParams, c, Part::left, {0, 0.3}));
  EXPECT_FALSE(in_part(kParams, c, Part::left, {0, 0.1}));   // in the removed stripe
  EXPECT_FALSE(in_part(kParams, c, Part::left, {0, -0.3}));
  EXPECT_TRUE(in_part(kParams, c, Part::right, {0.2, -0.4}));
  EXPECT_TRUE(in_part(kParams, c, Part::left, {0, 0.5}));    // on the circle: closed
  PhiConfig d{{0, 0}, 0, 0.5};  // Φ_L scaled by 1/2, Φ_R by 3/2 about the centre
  EXPECT_FALSE(in_part(kParams, d, Part::left, {0, 0.3}));
  EXPECT_TRUE(in_part(kParams, d, Part::left, {0, 0.2}));
  EXPECT_TRUE(in_part(kParams, d, Part::right, {0, -0.7}));
  EXPECT_FALSE(in_part(kParams, d, Part::right, {0, -0.2}));
}

TEST(Phi, Lemma641InclusionEROfAnyLeftPointContainsPhiR) {
  support::Rng rng(5);
  for (int i = 0; i < 2000; ++i) {
    PhiConfig c{{rng.uniform(-1, 1), rng.uniform(-1, 1)}, rng.uniform(-3, 3), i % 2 ? rng.uniform(-0.9, 0.9) : 0.0};
    Vec2 a = c.c + Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    Vec2 b = c.c + Vec2{rng.uniform(-1, 1), rng.uniform(-1, 1)};
    if (!in_part(kParams, c, Part::left, a) || !in_part(kParams, c, Part::right, b)) continue;
    EXPECT_TRUE(in_E_R(kParams, {a, c.theta}, b));
    EXPECT_TRUE(in_E_L(kParams, {b, c.theta}, a));
  }
}

TEST(Phi, StepFeasibilityNeedsTheWitnessForDef622) {
  SteppingModel m = model(false);
  Stance a{{{0, 0.3}, 0}, {{0, -0.3}, 0}};
  Stance b = a;
  b.right.p = {0.3, -0.3};
  PhiConfig w{{0.1, 0}, 0, 0};
  EXPECT_EQ(why_step_infeasible(m, a, b, w), "");
  EXPECT_NE(why_step_infeasible(m, a, b, std::nullopt), "");
  PhiConfig far{{2, 0}, 0, 0};
  EXPECT_NE(why_step_infeasible(m, a, b, far).find("point 6"), std::string::npos);
  // A long step with acceptable stances (Def. 6.5.1): Φ with δ near 1 holds its three feet.
  Stance c{{{0, 0.2}, 0}, {{0, -0.2}, 0}};
  Stance c2 = c;
  c2.right.p = {0.85, -0.3};
  EXPECT_EQ(why_step_infeasible(model(true), c, c2, std::nullopt), "");
  auto hw = homothety_witness(model(true), c, c2);
  ASSERT_TRUE(hw.has_value());
  EXPECT_GT(hw->delta, 0.98);
  // Orientation constraint (μ-property): turning one foot by 45° breaks |θ_L - θ_R| <= 36.9°.
  Stance d = a;
  d.right.theta = M_PI / 4;
  EXPECT_NE(why_step_infeasible(m, a, d, PhiConfig{{0, 0}, 0, 0}), "");
  // Both feet moving is not a step.
  Stance e = b;
  e.left.p = {0.1, 0.3};
  EXPECT_EQ(why_step_infeasible(m, a, e, w), "both feet move");
}

TEST(Phi, StepsToPathOnAHandMadeWalk) {
  Environment env = bar_environment();
  SteppingModel m = model(false);
  // Walk along +x, stepping over the bar at x = 1..1.05.
  StepPlan plan;
  Stance s{{{0, 0.25}, 0}, {{0, -0.25}, 0}};
  plan.stances.push_back(s);
  for (int k = 1; k <= 6; ++k) {
    bool left = k % 2 == 0;
    (left ? s.left : s.right).p.x += 0.4;
    plan.stances.push_back(s);
    Vec2 mid = 0.5 * (s.left.p + s.right.p);
    plan.witnesses.push_back({{mid.x - 0.05, 0}, 0, 0});
  }
  ASSERT_EQ(check_step_plan(env, m, plan), "");
  auto res = steps_to_phi_path(env, m, plan);
  ASSERT_EQ(res.failure, "");
  EXPECT_EQ(check_phi_path(env, kParams, res.path), "");
  // Tampering: a witness foot moved onto the bar is caught.
  auto bad = res.path;
  bad.witnesses[bad.witnesses.size() / 2].first = {1.025, 0.3};
  EXPECT_NE(check_phi_path(env, kParams, bad), "");
}

TEST(Phi, PathToStepsStepsOverTheBar) {
  Environment env = bar_environment();
  for (bool interior : {false, true}) {
    SteppingModel m = model(interior);
    PhiConfig s{{0, 0}, 0, 0}, g{{2.5, 0.2}, 0.3, interior ? 0.3 : 0.0};
    auto cert = certify_phi_path(env, kParams, {s, g});
    ASSERT_EQ(cert.failure, "");
    Stance start{{{0, 0.3}, 0}, {{0, -0.3}, 0}};
    Stance goal{{g.c + rotate({0, 0.2}, g.theta), g.theta}, {g.c + rotate({0, -0.4}, g.theta), g.theta}};
    auto res = phi_path_to_steps(env, m, cert.path, start, goal);
    ASSERT_EQ(res.failure, "") << "interior " << interior;
    EXPECT_GT(res.plan.stances.size(), 4u);
    EXPECT_EQ(check_step_plan(env, m, res.plan), "");
    // The feet cross the bar without touching it.
    EXPECT_GT(res.plan.stances.back().left.p.x, 1.05);
  }
}

TEST(Phi, RandomInstancesConvertBothWays) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed)
    for (bool interior : {false, true}) {
      auto inst = random_steps_instance(interior, seed);
      SteppingModel m = model(interior);
      ASSERT_EQ(check_step_plan(inst.env, m, inst.plan), "");
      EXPECT_EQ(steps_to_phi_path(inst.env, m, inst.plan).failure, "");
    }
}
