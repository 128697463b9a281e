// The shortening's straightening (shortening.hpp): after the rounds that save steps, plans of a
// lower cost steps + turn_weight * turn replace the plan. Checked against the same RRT run with
// the straightening off (turn_weight 0), whose plan is where the straightening starts from.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "planners/discrete/shortening.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/discrete/corridor_fixtures.hpp"

namespace footlab::planners::discrete {
namespace {

using namespace testing_fixtures;

// The feet's turn of a plan, from its steps alone (rad).
double plan_turn(const scene::Plan& p) {
  double sum = 0;
  for (const scene::Step& s : p.steps) sum += std::abs(s.theta_deg) * std::numbers::pi / 180;
  return sum;
}

TEST(Straightening, NeverCostsMoreNeverInvalid) {
  // A corridor with a box on one side and a 4 cm bar lying across it: a straight walk exists,
  // and the RRT's plans turn their feet back and forth.
  const scene::Scene s = corridor({}, {box(1.0, -0.55, 0.3, 0.3, 0.5, 0.6), box(1.8, 0, 0.02, 0.04, 1.8, 0.04)});
  const SimpleSetup setup(hrp2(), s, model(), direct_legs(), 0.05);
  const StepVerifier verifier(hrp2(), s, model());
  const double w = ShorteningOptions{}.turn_weight;
  ASSERT_GT(w, 0);
  int straighter = 0;
  for (std::uint64_t seed : {1, 2, 3, 4}) {
    Termination t;
    t.max_iterations = 200000;
    PlannerSettings unstraightened;
    unstraightened.turn_weight = 0;
    const SolveResult a = setup.solve("rrt", seed, t, unstraightened);
    const SolveResult b = setup.solve("rrt", seed, t);
    ASSERT_TRUE(a.plan.found && b.plan.found) << "seed " << seed;
    const double cost_a = static_cast<double>(a.plan.steps.size()) + w * plan_turn(a.plan);
    const double cost_b = static_cast<double>(b.plan.steps.size()) + w * plan_turn(b.plan);
    EXPECT_LE(cost_b, cost_a + 1e-9) << "seed " << seed;
    // A plan replaced saves at least one grid step of turn (min_turn_gain).
    if (cost_b < cost_a - 1e-9) {
      EXPECT_LE(cost_b, cost_a - w * ShorteningOptions{}.min_turn_gain + 1e-9) << "seed " << seed;
      ++straighter;
    }
    expect_plan_valid(setup, verifier, s, b.plan, "seed " + std::to_string(seed));
  }
  EXPECT_GT(straighter, 0);
}

TEST(Straightening, ANegativeTurnWeightIsABadFlag) {
  const std::string env = std::string(FOOTLAB_SOURCE_DIR) + "/examples/setup1-bedroom.json";
  const auto r = testing::run_cli("plan discrete " + env + " --turn-weight -1");
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find("--turn-weight"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace footlab::planners::discrete
