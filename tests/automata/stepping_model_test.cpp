#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "automata/lattice_astar.hpp"
#include "automata/stepping_model.hpp"
#include "automata/stepping_replay.hpp"
#include "automata/universal.hpp"
#include "automata/universal_obstruction.hpp"
#include "automata/uturn.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {

SteppingCapabilities model(const std::string& text, std::optional<double> angle = std::nullopt) {
  const support::Json doc = support::parse_json(text, "MODEL.json");
  return stepping_from_model_json(support::JsonField(doc, "MODEL.json"), angle);
}

// A small walking model in the format of `wpg transitions`: forward, sideways, and +-15 degree
// turns with the left foot supporting; the right rows mirrored. Rows carry a fourth column and
// the document unknown fields, which the reader ignores.
const char* kModel = R"({"left": [[0.2, -0.2, 0, 0.05], [0, -0.2, 0, 0.05], [0, -0.25, 15, 0.05], [0, -0.2, -15, 0.05],
                                  [-0.1, -0.2, 0, 0.05]],
                         "right": [[0.2, 0.2, 0, 0.05], [0, 0.2, 0, 0.05], [0, 0.25, -15, 0.05], [0, 0.2, 15, 0.05],
                                   [-0.1, 0.2, 0, 0.05]],
                         "counts": {"kept": 5, "grid": 600}, "swing": {"heights": [0.05]}, "robot": {"name": "toy"}})";

TEST(SteppingModel, SupportsAndOrientationsAreTheStates) {
  const SteppingCapabilities caps = model(kModel);
  EXPECT_EQ(caps.source, "wpg-model");
  ASSERT_EQ(caps.sequences.size(), 10u);
  EXPECT_EQ(caps.sequences[2].theta, Rational(1, 12));  // 15 degrees
  EXPECT_EQ(caps.sequences[7].label, "right[2]");
  const SteppingMachine sm = stepping_to_machine(caps, 0.05);
  // 24 orientations of 15 degrees for each support foot.
  EXPECT_EQ(sm.machine.state_count(), 48u);
  EXPECT_EQ(sm.machine.state_name(0), "L@0");
  for (const Transition& t : sm.machine.transitions()) EXPECT_NE(sm.posture[t.from], sm.posture[t.to]);  // alternation
  EXPECT_LE(sm.max_snapping_error, 0.05 * std::sqrt(0.5));
  // The half turn is an involution satisfying conditions 1-2 of Def. 2.2.4.
  ASSERT_TRUE(sm.machine.uturn.has_value());
  EXPECT_EQ(sm.machine.state_name((*sm.machine.uturn)[0]), "L@1");
  EXPECT_TRUE(check_involution(sm.machine, *sm.machine.uturn).ok);
}

// Turns of 30/7 degrees (the thesis's grid of 15 angles in [-30, 30] would give such angles).
const char* kTurning = R"({"left": [[0.2, -0.2, 4.2857142857142856], [0.2, -0.2, 0]],
                           "right": [[0.2, 0.2, -4.2857142857142856], [0.2, 0.2, 0]]})";

TEST(SteppingModel, AngleResolutionRoundsAndRecordsTheChange) {
  const SteppingCapabilities caps = model(kTurning, 5.0);
  EXPECT_EQ(caps.sequences[0].theta, Rational(1, 36));  // 5 degrees
  EXPECT_NEAR(caps.sequences[0].theta_rounding_deg, 0.7142857142857144, 1e-12);
  EXPECT_EQ(stepping_to_machine(caps, 0.01).machine.state_count(), 144u);
  // Without it the exact angle generates too many orientations: a one-line error naming the flag.
  const SteppingCapabilities exact = model(kTurning);
  try {
    stepping_to_machine(exact, 0.01, 1000, "--angle-resolution");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--angle-resolution"), std::string::npos) << e.what();
  }
  EXPECT_THROW(model(kModel, 7.0), InputError);  // 360 / 7 is not an integer
  EXPECT_THROW(model(kModel, 0.0), InputError);
}

TEST(SteppingModel, RejectsBadRows) {
  EXPECT_THROW(model(R"({"left": [[0.2, -0.2]], "right": []})"), InputError);
  EXPECT_THROW(model(R"({"left": [[0.2, "a", 0]], "right": []})"), InputError);
  EXPECT_THROW(model(R"({"left": []})"), InputError);
  try {
    model(R"({"left": [[0.2, -0.2, 0]], "right": [[0.1, 0.2, 0], [0.2]]})");
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("MODEL.json: right[1]"), std::string::npos) << e.what();
  }
}

TEST(SteppingModel, DecimalRationalIsTheShortestDecimal) {
  EXPECT_EQ(decimal_rational(0.05), Rational(1, 20));
  EXPECT_EQ(decimal_rational(-15), Rational(-15));
  EXPECT_EQ(decimal_rational(-0.35 + 0.7 * 3 / 14), Rational(-1, 5));  // -0.2 up to the last bit: 1 ulp apart
}

// Fig. 2.4 reconstructed (stepping_test.cpp): the shortest walk from P@0 to (P@1/2, 3, -2) has
// 5 forward steps and 5 quarter turns.
TEST(LatticeAstar, FindsAShortestWalkThatReplays) {
  const support::Json doc = support::parse_json(R"({"postures": {"P": {"u": 0, "v": -0.2, "psi": "0"}},
      "sequences": [{"from": "P", "to": "P", "x": 1, "y": 0, "theta": "0"},
                    {"from": "P", "to": "P", "x": 0, "y": 0, "theta": "1/2"}]})", "s.json");
  const SteppingCapabilities caps = stepping_from_json(support::JsonField(doc, "s.json"));
  const SteppingMachine sm = stepping_to_machine(caps, 1.0);
  const Configuration source{0, 0, 0}, target{1, 3, -2};
  const LatticeAstarResult r = lattice_astar(sm.machine, source, target, 100000);
  ASSERT_TRUE(r.found);
  EXPECT_EQ(r.walk.size(), 10u);
  EXPECT_TRUE(check_witness(sm.machine, source, target, witness_of_walk(r.walk)).ok);
  const FootstepReplay fr = replay_footsteps(caps, sm, source, target, r.walk);
  EXPECT_TRUE(fr.ok) << fr.failure;
  EXPECT_NEAR(fr.drift, 0, 1e-12);
  // A walk that ends elsewhere, or skips a turn, fails the footstep replay.
  EXPECT_FALSE(replay_footsteps(caps, sm, source, Configuration{1, 3, -1}, r.walk).ok);
  std::vector<TransitionId> cut(r.walk.begin() + 1, r.walk.end());
  EXPECT_FALSE(replay_footsteps(caps, sm, source, target, cut).ok);
  // An unreachable target within the limit: no answer, never a "not found".
  Machine even;
  even.add_state("q");
  even.add_transition(0, 2, 0, 0);
  const LatticeAstarResult none = lattice_astar(even, {0, 0, 0}, {0, 1, 0}, 1000);
  EXPECT_FALSE(none.found);
  EXPECT_TRUE(none.exhausted);
}

TEST(LatticeAstar, LayersCountTheReachableSet) {
  Machine m;
  m.add_state("q");
  for (auto [x, y] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) m.add_transition(0, x, y, 0);
  const std::vector<LatticeLayer> layers = lattice_layers(m, {0, 0, 0}, 3, 1000);
  std::size_t by_steps[4] = {0, 0, 0, 0};
  for (const LatticeLayer& l : layers) ++by_steps[l.steps];
  EXPECT_EQ(by_steps[0], 1u);  // the L1 spheres of radius 0..3 on Z^2
  EXPECT_EQ(by_steps[1], 4u);
  EXPECT_EQ(by_steps[2], 8u);
  EXPECT_EQ(by_steps[3], 12u);
}

TEST(UniversalObstruction, UnreachableConfigurationsComeWithReplayedCertificates) {
  // Even x-steps only: App. A stops at step 2; (q, +-1, v) is unreachable mod 2.
  Machine even;
  even.add_state("q");
  for (auto [x, y] : {std::pair{2, 0}, {-2, 0}, {0, 1}, {0, -1}, {2, 1}, {-2, -1}}) even.add_transition(0, x, y, 0);
  const UniversalResult r = decide_universal(even, 0);
  ASSERT_FALSE(r.universal);
  const auto examples = unreachable_examples(even, r);
  ASSERT_FALSE(examples.empty());
  for (const UnreachableConfiguration& c : examples) {
    EXPECT_TRUE(c.certified) << c.why;
    EXPECT_TRUE(mpz_odd_p(c.target.x.get_mpz_t())) << c.target.x.get_str();
  }
  // A state nobody reaches.
  Machine split;
  split.add_state("a");
  split.add_state("b");
  split.add_transition(0, 1, 0, 0);
  split.add_transition(1, 0, 0, 0);
  const UniversalResult s = decide_universal(split, 0);
  ASSERT_EQ(s.failed_step, UniversalStep::unreachable_state);
  const auto states = unreachable_examples(split, s);
  ASSERT_EQ(states.size(), 1u);
  EXPECT_EQ(states[0].target.state, 1u);
  EXPECT_TRUE(states[0].certified);
}

TEST(SteppingModel, CliConvertsAModelAndRejectsAFlagItCannotUse) {
  const auto dir = std::filesystem::temp_directory_path();
  const std::string path = (dir / "footlab-automata-MODEL.json").string();
  std::ofstream(path) << kModel;
  const std::string out = (dir / "footlab-automata-model-machine.json").string();
  const auto r = testing::run_cli("2cm from-steps " + path + " --resolution 0.05 -o " + out + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::Json::parse(r.out);
  EXPECT_EQ(doc["source"], "wpg-model");
  EXPECT_EQ(doc["states"], 48);
  EXPECT_EQ(doc["half_turn"], true);
  EXPECT_LE(doc["max_snapping_error"].get<double>(), doc["snapping_error_bound"].get<double>());
  const auto u = testing::run_cli("2cm universal " + out + " --from L@0 --json");
  ASSERT_EQ(u.exit_code, 0) << u.err;
  EXPECT_TRUE(support::Json::parse(u.out).contains("universal"));
  const std::string fig = (dir / "footlab-automata-reachable.png").string();
  std::filesystem::remove(fig);
  const auto f = testing::run_cli("2cm reachable " + path + " --resolution 0.05 --steps 2 -o " + fig + " --json");
  ASSERT_EQ(f.exit_code, 0) << f.err;
  const support::Json counts = support::Json::parse(f.out)["first_reached"];
  ASSERT_EQ(counts.size(), 3u);
  EXPECT_EQ(counts[0]["configurations"], 1);
  EXPECT_EQ(counts[1]["configurations"], 5);  // the five left rows, five distinct states and points
  EXPECT_TRUE(std::filesystem::exists(fig));
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm reachable " + path + " --resolution 0.05 --steps 9 -o " + fig)));
  const std::string steps = (dir / "footlab-automata-steps-angle.json").string();
  std::ofstream(steps) << R"({"postures": {"P": {"u": 0, "v": 0, "psi": 0}}, "sequences": []})";
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm from-steps " + steps + " --resolution 0.1 --angle-resolution 5")));
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm from-steps " + path + " --resolution 0.1 --angle-resolution 7")));
}

}  // namespace
}  // namespace footlab::automata
