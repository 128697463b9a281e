#include <gtest/gtest.h>

#include "automata/four_vectors.hpp"
#include "automata/four_vectors_box.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"
#include "tests/automata/uturn_helpers.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {
using testing::machine_from_text;
using testing::temp_file;

// Unit steps; a wall x = 0, |y| <= 2 and a ring around (5, 5).
const char* kWalled = R"({"states": ["q"], "transitions": [["q",1,0,"q"],["q",-1,0,"q"],["q",0,1,"q"],["q",0,-1,"q"]],
  "uturn": {"q": "q"},
  "guards": {"q": [[0,-2],[0,-1],[0,0],[0,1],[0,2],[4,5],[6,5],[5,4],[5,6]]}})";

FourVecResult decide(const Machine& m, const Configuration& s, const Configuration& t) {
  return reach_fourvec(m, s, t, "walled.json");
}

TEST(FourVectors, AppCLoopsReplayOnRandomMachines) {
  int built = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    support::Rng rng(seed);
    RandomUturnSpec spec;
    spec.states = 5;
    spec.transitions = 4;
    const RandomUturnMachine rm = random_uturn_machine(spec, rng);
    UturnPaths uturn(rm.machine, rm.involution);
    const FourVectorsAttempt a = four_vectors_app_c(rm.machine, uturn);
    if (!a.property) continue;
    ++built;
    const FourVectors& fv = *a.property;
    EXPECT_NE(fv.delta, 0);
    for (StateId h = 0; h < rm.machine.state_count(); ++h) {
      EXPECT_TRUE(check_witness(rm.machine, {h, 0, 0}, {h, fv.ux, fv.uy}, Witness{fv.loops[h][0], {}}).ok);
      EXPECT_TRUE(check_witness(rm.machine, {h, 0, 0}, {h, -fv.vx, -fv.vy}, Witness{fv.loops[h][3], {}}).ok);
      EXPECT_TRUE(check_witness(rm.machine, {h, 0, 0}, {h, 0, -fv.delta}, Witness{fv.delta_loops[h][3], {}}).ok);
    }
  }
  EXPECT_GT(built, 10);
}

TEST(FourVectors, HypothesesOfTheoremTwoThreeThree) {
  const Machine line = machine_from_text(R"({"states": ["q"], "transitions": [["q",1,1,"q"],["q",-1,-1,"q"]], "uturn": {"q": "q"}})");
  UturnPaths u1(line, {0});
  EXPECT_NE(four_vectors_app_c(line, u1).reason.find("collinear"), std::string::npos);
  const Machine split = machine_from_text(
      R"({"states": ["a","b"], "transitions": [["a",1,0,"a"],["a",-1,0,"a"],["b",0,1,"b"],["b",0,-1,"b"]], "uturn": {"a": "a", "b": "b"}})");
  UturnPaths u2(split, {0, 1});
  EXPECT_NE(four_vectors_app_c(split, u2).reason.find("strongly connected"), std::string::npos);
  const FourVecResult r = reach_fourvec(split, {0, 0, 0}, {0, 3, 0}, "split.json");
  EXPECT_FALSE(r.property);
}

TEST(FourVectors, TheFourCasesOfAppendixB) {
  const Machine m = machine_from_text(kWalled);
  const FourVecResult probe = decide(m, {0, 40, 0}, {0, -40, 1});
  ASSERT_TRUE(probe.property) << probe.reason;
  const std::int64_t R = probe.radius;
  EXPECT_EQ(probe.d_obs, 6);
  EXPECT_EQ(probe.app_b_case, 1);
  EXPECT_TRUE(probe.reachable);
  // Case 2 and 3: from inside to far outside and back, around the wall.
  FourVecResult r = decide(m, {0, 1, 0}, {0, -3 * R, 7});
  EXPECT_EQ(r.app_b_case, 2);
  EXPECT_TRUE(r.reachable);
  r = decide(m, {0, -3 * R, 7}, {0, -1, 0});
  EXPECT_EQ(r.app_b_case, 3);
  EXPECT_TRUE(r.reachable);
  // Case 4: both inside, the other side of the wall; and the enclosed cell (5, 5).
  r = decide(m, {0, 1, 0}, {0, -1, 0});
  EXPECT_EQ(r.app_b_case, 4);
  EXPECT_TRUE(r.reachable);
  r = decide(m, {0, 5, 5}, {0, -1, 0});
  EXPECT_EQ(r.app_b_case, 4);
  EXPECT_FALSE(r.reachable);
  r = decide(m, {0, 3 * R, 3 * R}, {0, 5, 5});
  EXPECT_EQ(r.app_b_case, 3);
  EXPECT_FALSE(r.reachable);
  // Forbidden endpoints.
  EXPECT_FALSE(decide(m, {0, 0, 0}, {0, 9, 9}).reachable);
  EXPECT_TRUE(probe.witness.has_value());
}

TEST(FourVectors, ParityMakesFarTargetsUnreachable) {
  const Machine m = machine_from_text(R"({"states": ["q"], "transitions": [["q",2,0,"q"],["q",-2,0,"q"],["q",0,1,"q"],["q",0,-1,"q"]],
    "uturn": {"q": "q"}, "guards": {"q": [[0,0]]}})");
  const FourVecResult r = decide(m, {0, 100, 0}, {0, -101, 0});
  EXPECT_EQ(r.app_b_case, 1);
  EXPECT_FALSE(r.reachable);
  EXPECT_TRUE(decide(m, {0, 100, 0}, {0, -100, 3}).reachable);
}

TEST(FourVectors, WitnessThroughAnAddedObstacleIsDetected) {
  const Machine m = machine_from_text(kWalled);
  const Configuration s{0, 1, 0}, t{0, -1, 0};
  const FourVecResult r = decide(m, s, t);
  ASSERT_TRUE(r.witness);
  const Guards g = machine_guards(m, "walled.json");
  ASSERT_TRUE(check_guarded_witness(m, g, s, t, *r.witness).ok);
  // Forbid a configuration the witness visits (its first step).
  Guards blocked = g;
  const Transition& first = m.transition(r.witness->cycles.empty() || r.witness->cycles[0].position > 0
                                             ? r.witness->walk[0]
                                             : r.witness->cycles[0].cycle[0]);
  blocked.of_state[0].forbidden.emplace_back(s.x + first.dx, s.y + first.dy);
  std::sort(blocked.of_state[0].forbidden.begin(), blocked.of_state[0].forbidden.end());
  EXPECT_FALSE(check_guarded_witness(m, blocked, s, t, *r.witness).ok);
}

TEST(FourVectors, AgreesWithBoxSearchOnRandomGuardedMachines) {
  int reachable = 0, total = 0;
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    support::Rng rng(seed);
    RandomUturnSpec spec;
    spec.states = 3;
    spec.transitions = 3;
    spec.max_weight = 1;
    spec.direct_uturn_probability = 1;
    RandomUturnMachine rm = random_uturn_machine(spec, rng);
    Machine m = rm.machine;
    m.guards = {{"q0", {{0, 0}, {1, 0}, {-1, 1}}}, {"q1", {{2, 2}, {0, 1}}}};
    const Guards g = machine_guards(m, "random");
    UturnPaths uturn(m, rm.involution);
    if (!four_vectors_app_c(m, uturn).property) continue;
    const Configuration s{1, 3, -2}, t{0, static_cast<long>(rng.below(20)) - 10, 4};
    const FourVecResult r = reach_fourvec(m, g, uturn, s, t);
    ++total;
    reachable += r.reachable;
    const BoxSearch bfs(m, g, 4 * r.radius, true, s, 100'000'000, "test");
    if (bfs.visited(t)) {
      EXPECT_TRUE(r.reachable) << "seed " << seed;
    }
  }
  EXPECT_GT(total, 5);
  EXPECT_GT(reachable, 0);
}

TEST(FourVectorsCli, ReachEngineFourvec) {
  const std::string f = temp_file("walled.json", kWalled);
  auto r = footlab::testing::run_cli("2cm reach " + f + " --from q,1,0 --to q,-1,0 --engine fourvec --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json j = support::parse_json(r.out, "out");
  EXPECT_TRUE(j["reachable"].get<bool>());
  EXPECT_EQ(j["app_b_case"], 4);
  const std::string formula = temp_file("formula.json",
      R"({"states": ["q"], "transitions": [["q",1,0,"q"],["q",-1,0,"q"]], "uturn": {"q": "q"}, "guards": {"q": "x!=0"}})");
  r = footlab::testing::run_cli("2cm reach " + formula + " --from q,1,0 --to q,2,0 --engine fourvec");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
}

}  // namespace
}  // namespace footlab::automata
