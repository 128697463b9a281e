// High swings and long steps (planners/wpg/waist_drop.hpp, HalfStepShape): the waist drop of a
// long step, the via-point height of each swing, and the checks (a)-(c) of motion_checks.hpp on
// random raw and smoothed walks that use both; each check shown able to fail on them.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planners/robot/body.hpp"
#include "planners/wpg/motion_checks.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "planners/wpg/transition_model.hpp"
#include "planners/wpg/waist_drop.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }
constexpr double kDeg = std::numbers::pi / 180;

std::vector<Sample> samples(const robot::Robot& robot, const Sequence& seq) {
  return sample(robot, seq, robot.gait.sample_dt);
}

TEST(WaistDrop, OnlyLongStepsLowerTheWaistAndTheKneeKeepsItsBend) {
  EXPECT_EQ(waist_drop(R(), {0.1, -0.19, 0}), 0.0);
  const Placement long_step{0.35, -0.17, 0};
  const double drop = waist_drop(R(), long_step);
  EXPECT_GT(drop, 0.03);
  EXPECT_LE(drop, R().gait.max_waist_drop);
  EXPECT_EQ(waist_drop(constant_waist(R()), long_step), 0.0);
  // At touch-down (t1 of the downward half-step) the landing (right) knee is bent by at least
  // knee_min_deg, and the waist is down by the drop.
  const Sequence walk = make_walk(R(), Side::left, {long_step});
  const std::vector<Sample> s = sample(R(), walk, R().gait.sample_dt, R().gait.t1, R().gait.t1);
  ASSERT_TRUE(s.front().reachable);
  EXPECT_NEAR(s.front().state.waist_z, R().gait.waist_height - drop, 1e-12);
  EXPECT_GE(s.front().q[robot::joint_index(Side::right, 3)], R().gait.knee_min_deg * kDeg - 1e-9);
  // Back at the waist height in the via-point posture at the end.
  EXPECT_NEAR(walk.at(walk.duration()).waist_z, R().gait.waist_height, 1e-12);
}

TEST(WaistDrop, MakesTheLongStraightStepOfTheGridFeasible) {
  const robot::SelfCollision collision(R());
  const Placement step{0.35, -0.17, 0};
  EXPECT_TRUE(evaluate_transition(R(), collision, step).kept);
  const robot::Robot constant = constant_waist(R());
  const robot::SelfCollision constant_collision(constant);
  EXPECT_FALSE(evaluate_transition(constant, constant_collision, step).reachable);
}

// f_sigma (§3.1) along a transition's trajectory: a short straight step is feasible by Ch. 3's
// margins too; a step turned by 30 degrees is kept by §5.1.1's criterion (its hip yaw reaches
// the limit, JL = 0) but not by f_sigma's 3 degree joint margin.
TEST(TransitionFeasibility, IsStricterThanTheModelsCriterion) {
  const robot::SelfCollision collision(R());
  const TransitionVerdict straight = evaluate_transition(R(), collision, {0.1, -0.19, 0});
  ASSERT_TRUE(straight.kept);
  const Feasibility f = transition_feasibility(R(), collision, straight);
  EXPECT_TRUE(f.reachable);
  EXPECT_GE(f.f_sigma, 0);
  EXPECT_GT(f.samples, 100u);
  // The longest straight stride is kept, but its multibody ZMP strays more than sigma_ZD from
  // the pendulum's (the swing leg's mass is not in the pendulum).
  const TransitionVerdict longest = evaluate_transition(R(), collision, {0.35, -0.22, 0});
  ASSERT_TRUE(longest.kept);
  const Feasibility g = transition_feasibility(R(), collision, longest);
  EXPECT_LT(g.zd_term, 0);
  EXPECT_LT(g.f_sigma, 0);
}

// With the waist at the mean of the feet's yaws (§4.3.1) a 30° turn puts each hip yaw 15° from
// its rest, so f_sigma's 3° joint margin holds on the widest turned step (with the support's
// yaw, (4.15), the support hip sat on its 30° limit: jl_term < 0).
TEST(TransitionFeasibility, ThirtyDegreeTurnsKeepTheJointMargin) {
  const robot::SelfCollision collision(R());
  for (double turn : {-30.0, 30.0}) {
    const TransitionVerdict turned = evaluate_transition(R(), collision, {0.0, -0.32, turn * kDeg});
    ASSERT_TRUE(turned.kept) << turn;
    const Feasibility f = transition_feasibility(R(), collision, turned);
    EXPECT_GE(f.jl_term, 0) << turn;
    EXPECT_GE(f.f_sigma, 0) << turn;
  }
}

TEST(SwingHeights, EachSwingReachesItsViaPointHeight) {
  const std::vector<Placement> steps = {{0.2, -0.19, 0}, {0.2, 0.19, 0}, {0.2, -0.19, 0}};
  const std::vector<double> heights = {0.2, 0.1, 0.15, 0.2};  // the last: the final rise
  const Sequence walk = make_walk(R(), Side::left, steps, BoundarySolve::at_rest, heights);
  // Swing k comes down in half-step 2k; its highest point is its via point at the start.
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const HalfStep& down = walk.half_step(2 * k);
    EXPECT_EQ(down.shape().via_z, heights[k]);
    const int foot = static_cast<int>(robot::other(down.support()));
    double top = 0;
    for (double t = walk.start(2 * k); t <= walk.start(2 * k) + down.duration(); t += 0.005)
      top = std::max(top, walk.at(t).foot[foot][2]);
    EXPECT_NEAR(top, heights[k], 1e-12) << "swing " << k;
  }
  EXPECT_EQ(walk.half_step(walk.size() - 1).shape().via_z, heights.back());
  const int raised = static_cast<int>(robot::other(walk.half_step(walk.size() - 1).support()));
  EXPECT_NEAR(walk.at(walk.duration()).foot[raised][2], heights.back(), 1e-12);
}

// Straight and turned long steps, feet 0.15-0.25 m apart, each swing at a random height.
std::vector<Placement> long_steps(support::Rng& rng, Side first, int transitions) {
  std::vector<Placement> s;
  Side support = first;
  for (int i = 0; i < transitions; ++i) {
    const double sign = robot::lateral_sign(robot::other(support));
    s.push_back({rng.uniform(0.25, 0.35), sign * rng.uniform(0.15, 0.25), sign * rng.uniform(-10, 10) * kDeg});
    support = robot::other(support);
  }
  return s;
}

TEST(SteppingCapability, RawAndSmoothedLongHighWalksPassTheChecks) {
  const robot::SelfCollision collision(R());
  support::Rng rng(29);
  std::size_t lowered = 0;
  for (int i = 0; i < 5; ++i) {
    const Side first = i % 2 == 0 ? Side::left : Side::right;
    const std::vector<Placement> steps = long_steps(rng, first, 3);
    const std::vector<double> heights = random_swing_heights(rng, R(), 3);
    for (const Placement& p : steps) lowered += waist_drop(R(), {p.x, std::abs(p.y) * -1, 0}) > 0;
    Sequence seq = make_walk(R(), first, steps, BoundarySolve::at_rest, heights);
    std::vector<Eigen::Vector3d> composed;
    for (const Placement& p : steps) composed.emplace_back(p.x, p.y, p.yaw);
    for (int smoothed = 0; smoothed < 2; ++smoothed) {
      if (smoothed) smooth(R(), seq, kinematic_check(R(), collision));
      const std::vector<Sample> s = samples(R(), seq);
      const CentralZmpCheck a = central_zmp_check(R(), s);
      EXPECT_LT(a.max_error, 2e-4) << "walk " << i << " smoothed " << smoothed << " at " << a.at;
      const SlideCheck b = slide_check(R(), s);
      EXPECT_EQ(b.violations, 0u) << "walk " << i << " smoothed " << smoothed << " at " << b.at;
      EXPECT_GE(b.min_height_moving, R().gait.h_clear - 1e-12);
      EXPECT_TRUE(landing_check(s, first, composed).ok()) << "walk " << i;
    }
  }
  EXPECT_GT(lowered, 5u);  // the walks do lower the waist
}

TEST(SteppingCapability, TheGeneralFormSeesAWaistMovingWhileTheCoMAccelerates) {
  // Overlaps beyond the smoothing's bounds put the waist's descent of one transition on the ZMP
  // shift of another: the column (the sum of the pendulums) is then not the physical ZMP, and
  // check (a) must say so; with the waist at its height the same overlaps keep it exact.
  const std::vector<Placement> steps = {{0.35, -0.17, 0}, {0.35, 0.17, 0}, {0.35, -0.17, 0}};
  auto worst = [&](const robot::Robot& robot) {
    Sequence seq = make_walk(robot, Side::left, steps);
    for (std::size_t k = 0; k + 1 < seq.size(); ++k) seq.set_overlap(k, k % 2 ? 2.2 : 2.3);
    return central_zmp_check(robot, samples(robot, seq)).max_error;
  };
  EXPECT_GT(worst(R()), 2e-4);  // the threshold of check (a)
  EXPECT_LT(worst(constant_waist(R())), 2e-4);
}

TEST(SteppingCapability, EveryPairOfHeightsIsEvaluatedAndTheDefaultIsTheThesisModel) {
  TransitionGrid small;
  small.x = {0.0, 0.35, 8};
  small.y = {-0.22, -0.17, 2};
  small.theta_deg = {0, 0, 1};
  const std::vector<TransitionVerdict> at_via = evaluate_grid(R(), small, 2, false);
  const std::vector<TransitionVerdict> all = evaluate_grid(R(), small, 2, false, true);
  const std::size_t H = R().gait.swing_heights.size();
  ASSERT_EQ(all.size(), at_via.size() * H * H);
  const std::size_t via = static_cast<std::size_t>(
      std::find(R().gait.swing_heights.begin(), R().gait.swing_heights.end(), R().gait.via_z) -
      R().gait.swing_heights.begin());
  for (std::size_t i = 0; i < at_via.size(); ++i) {
    const TransitionVerdict& v = all[(i * H + via) * H + via];
    EXPECT_EQ(v.kept, at_via[i].kept);
    EXPECT_EQ(v.min_joint_margin, at_via[i].min_joint_margin);
  }
  const support::Json model = model_json(R(), small, all);
  ASSERT_TRUE(model.contains("swings"));
  std::size_t kept_at_via = 0;
  for (const TransitionVerdict& v : at_via) kept_at_via += v.kept;
  EXPECT_EQ(model["left"].size(), kept_at_via);
}

}  // namespace
}  // namespace footlab::planners::wpg
