// The two steering mechanisms of the gamepad experiment (§3.5.3) on constructed streams, and the
// independent check that reads the executed steps back from the walk.
#include <gtest/gtest.h>

#include <numbers>

#include "planners/feasibility/executed_walk.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "planners/feasibility/steer.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"
#include "tests/planners/feasibility/permissive_approximation.hpp"

namespace footlab::planners::feasibility {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

const StepEvaluator& E() {
  static const StepEvaluator e(robot::default_robot());
  return e;
}

const approx::CompiledApproximation& permissive() {
  static const approx::CompiledApproximation f = permissive_approximation();
  return f;
}

// From the start posture (the left foot at (0, 0.19), both feet straight): a step in place, and a
// narrow stance with the left foot turned in, whose 4 parameters (orientations dropped) are those
// of a feasible step.
const Request kInPlace{0.0, 0.19, 0.0};
const Request kTurnedNarrow{0.0, 0.175, -20 * kDeg};

double f_sigma_from_start(const Request& q) { return E().evaluate({{0, 0.19, 0}, {q.x, q.y, q.yaw}}).f_sigma; }

Stream one_period(std::size_t in_place, const std::vector<Request>& then) {
  Stream s;
  s.requests.assign(in_place, kInPlace);
  s.requests.insert(s.requests.end(), then.begin(), then.end());
  EXPECT_EQ(s.requests.size(), 40u);  // one 0.8 s period of 20 ms requests
  return s;
}

SteerResult run(const Stream& s, Mechanism m, std::size_t budget = 8) {
  SteerOptions o;
  o.mechanism = m;
  o.budget = budget;
  o.jobs = 2;
  return steer(permissive(), E(), s, o);
}

TEST(Steer, TheConstructedStepIsInfeasibleOnlyThroughItsOrientation) {
  EXPECT_GT(f_sigma_from_start(kInPlace), 0);
  EXPECT_LE(f_sigma_from_start(kTurnedNarrow), 0);
  EXPECT_GT(f_sigma_from_start({kTurnedNarrow.x, kTurnedNarrow.y, 0}), 0);
  const double x[4] = {0, 0.19, kTurnedNarrow.x, kTurnedNarrow.y};
  EXPECT_GT(permissive().evaluate(x), 0);
}

TEST(Steer, TheThesisMechanismExecutesTheInfeasibleCandidate) {
  const SteerResult r = run(one_period(20, std::vector<Request>(20, kTurnedNarrow)), Mechanism::thesis);
  EXPECT_EQ(r.judged_feasible, 40u);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].request_index, 39u);
  EXPECT_EQ(r.steps[0].step.to.yaw, kTurnedNarrow.yaw);
  EXPECT_LE(r.steps[0].truth.f_sigma, 0);
  EXPECT_EQ(r.infeasible_executed(), 1u);
  EXPECT_EQ(r.verification.evaluations, 0u);
}

TEST(Steer, TheVerifiedMechanismVetoesItAndFallsBack) {
  const SteerResult r = run(one_period(20, std::vector<Request>(20, kTurnedNarrow)), Mechanism::verified);
  ASSERT_EQ(r.steps.size(), 1u);
  const ExecutedStep& e = r.steps[0];
  EXPECT_EQ(e.request_index, 19u);  // the last request before the turned ones
  EXPECT_EQ(e.fallback, 20u);
  EXPECT_EQ(e.step.to.y, kInPlace.y);
  EXPECT_GT(e.truth.f_sigma, 0);
  EXPECT_EQ(r.infeasible_executed(), 0u);
  const VerificationStats& v = r.verification;
  EXPECT_EQ(v.vetoed_candidates, 1u);
  EXPECT_EQ(v.fallbacks_used, 1u);
  EXPECT_EQ(v.all_rejected, 0u);
  // The 19 repeats of the rejected request land where it does: skipped without an evaluation.
  EXPECT_EQ(v.evaluations, 2u);
  EXPECT_EQ(v.max_evaluations, 2u);
  EXPECT_EQ(v.rejected_requests, 1u);
  EXPECT_EQ(r.idle_periods, 0u);
}

TEST(Steer, TheVerifiedMechanismStandsWhenTheBudgetRunsOut) {
  // Distinct turned requests: each one costs an evaluation (turned by at most 23.8 degrees, so
  // that the foot left behind stays in the box: into_domain leaves them as they are).
  std::vector<Request> turned;
  for (int k = 0; k < 20; ++k) turned.push_back({0.0, 0.175, (-20 - 0.2 * k) * kDeg});
  for (const Request& q : turned) ASSERT_EQ(into_domain(q).yaw, q.yaw);
  for (const Request& q : {turned.front(), turned.back()}) ASSERT_LE(f_sigma_from_start(q), 0);
  SteerResult r = run(one_period(20, turned), Mechanism::verified, 5);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.idle_periods, 1u);
  EXPECT_EQ(r.idle_no_candidate, 0u);
  EXPECT_EQ(r.verification.vetoed_candidates, 1u);
  EXPECT_EQ(r.verification.all_rejected, 1u);
  EXPECT_EQ(r.verification.budget_exhausted, 1u);
  EXPECT_EQ(r.verification.max_evaluations, 5u);
  // With a budget that reaches back to the step in place, it is executed.
  r = run(one_period(20, turned), Mechanism::verified, 21);
  ASSERT_EQ(r.steps.size(), 1u);
  EXPECT_EQ(r.steps[0].request_index, 19u);
  EXPECT_EQ(r.verification.max_evaluations, 21u);
  EXPECT_EQ(r.verification.budget_exhausted, 0u);
  // Nothing feasible in the period: it stands without exhausting the budget.
  r = run(one_period(0, std::vector<Request>(40, kTurnedNarrow)), Mechanism::verified);
  EXPECT_TRUE(r.steps.empty());
  EXPECT_EQ(r.verification.evaluations, 1u);
  EXPECT_EQ(r.verification.budget_exhausted, 0u);
}

bool in_box(const Placement& p) { return p.x >= kXMin && p.x <= kXMax && p.y >= kYMin && p.y <= kYMax; }

TEST(Steer, RequestsAreTurnedIntoTheDomainOfTheApproximation) {
  support::Rng rng(7);
  std::size_t changed = 0;
  for (int k = 0; k < 20000; ++k) {
    const Request q{rng.uniform(-0.4, 0.4), rng.uniform(0.1, 0.35), rng.uniform(-30, 30) * kDeg};
    const Request r = into_domain(q);
    ASSERT_TRUE(in_box({r.x, r.y, 0})) << q.x << " " << q.y;
    ASSERT_TRUE(in_box(next_swing({r.x, r.y, r.yaw}))) << q.x << " " << q.y << " " << q.yaw;
    // The turn is reduced towards 0, never reversed or increased.
    ASSERT_GE(r.yaw * q.yaw, 0);
    ASSERT_LE(std::abs(r.yaw), std::abs(q.yaw));
    const bool inside = in_box({q.x, q.y, 0}) && in_box(next_swing({q.x, q.y, q.yaw}));
    if (inside) {
      ASSERT_TRUE(r.x == q.x && r.y == q.y && r.yaw == q.yaw);
    }
    changed += !inside;
  }
  EXPECT_GT(changed, 1000u);  // the sample does exercise the projection
}

TEST(Steer, ATurnedStepAtTheEdgeOfTheBoxNoLongerStrandsTheRobot) {
  // Landing at (0.24, 0.27) turned by 10 degrees leaves the old support foot at x = -0.28 from
  // the new one, outside the box: every later request would be out of domain. Turned by about
  // 2 degrees, it stays inside.
  const Request edge{0.24, 0.27, 10 * kDeg};
  ASSERT_FALSE(in_box(next_swing({edge.x, edge.y, edge.yaw})));
  Stream s;
  s.requests.assign(400, edge);  // ten step periods
  const SteerResult t = run(s, Mechanism::thesis);
  EXPECT_EQ(t.out_of_domain, 0u);
  EXPECT_EQ(t.turned_into_domain, 400u);
  EXPECT_EQ(t.steps.size(), 10u);  // the permissive approximation: a step at every boundary
  for (const ExecutedStep& e : t.steps) {
    EXPECT_TRUE(in_box(e.step.from)) << e.t;
    EXPECT_TRUE(in_box(next_swing(e.step.to))) << e.t;
    EXPECT_GT(e.step.to.yaw, 1 * kDeg);  // turned less than asked, but turned
    EXPECT_LT(e.step.to.yaw, edge.yaw);
  }
  EXPECT_EQ(run(s, Mechanism::verified).out_of_domain, 0u);
}

TEST(Steer, BadMechanismNamesAreInputErrors) {
  EXPECT_EQ(parse_mechanism("thesis", "--mechanism"), Mechanism::thesis);
  EXPECT_EQ(parse_mechanism("verified", "--mechanism"), Mechanism::verified);
  EXPECT_THROW(parse_mechanism("Verified", "--mechanism"), InputError);
  EXPECT_THROW(parse_mechanism("", "--mechanism"), InputError);
}

TEST(ExecutedWalk, TheStepsReadBackFromTheSamplesAreTheExecutedOnes) {
  // Three periods, alternating feet: two steps forward, then the turned narrow step (thesis).
  Stream s;
  for (const Request& q : {Request{0.1, 0.2, 3 * kDeg}, Request{0.05, 0.21, -2 * kDeg}, kTurnedNarrow})
    s.requests.insert(s.requests.end(), 40, q);
  const SteerResult r = run(s, Mechanism::thesis);
  ASSERT_EQ(r.steps.size(), 3u);
  const robot::Robot& robot = E().robot();
  const preview::PreviewWalk walk = executed_walk(robot, preview::PreviewGenerator(robot), r);
  const WalkCheck c = check_walk(E(), walk.samples, 2);
  ASSERT_EQ(c.steps.size(), 3u);
  EXPECT_LE(largest_difference(c.steps, r.steps), 1e-12);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(c.steps[k].left_swing, k % 2 == 0);
    EXPECT_EQ(c.steps[k].truth.f_sigma > 0, r.steps[k].truth.f_sigma > 0) << k;
  }
  EXPECT_EQ(c.infeasible, r.infeasible_executed());
  EXPECT_GE(c.infeasible, 1u);  // the turned step
  // A list that is not the walk's is told apart.
  std::vector<ExecutedStep> other = r.steps;
  other[1].step.to.x += 0.01;
  EXPECT_NEAR(largest_difference(c.steps, other), 0.01, 1e-12);
  other.pop_back();
  EXPECT_EQ(largest_difference(c.steps, other), std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace footlab::planners::feasibility
