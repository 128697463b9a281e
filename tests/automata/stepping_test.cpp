#include <gtest/gtest.h>

#include <cmath>

#include "automata/reach.hpp"
#include "automata/stepping.hpp"
#include "support/error.hpp"

namespace footlab::automata {
namespace {

SteppingCapabilities parse(const std::string& text) {
  const support::Json doc = support::parse_json(text, "s.json");
  return stepping_from_json(support::JsonField(doc, "s.json"));
}

// Fig. 2.4, reconstructed (the figure is a drawing): one posture, a sequence of two steps
// forward (1, 0) and one turning in place by pi/2. The machine has the four orientations as
// states, forward transitions (1,0), (0,1), (-1,0), (0,-1) and turning transitions (0,0).
TEST(Stepping, Figure24Reconstruction) {
  const SteppingCapabilities caps = parse(R"({"postures": {"P": {"u": 0, "v": -0.2, "psi": "0"}},
      "sequences": [{"from": "P", "to": "P", "x": 1, "y": 0, "theta": "0"},
                    {"from": "P", "to": "P", "x": 0, "y": 0, "theta": "1/2"}]})");
  const SteppingMachine sm = stepping_to_machine(caps, 1.0);
  ASSERT_EQ(sm.machine.state_count(), 4u);
  EXPECT_EQ(sm.machine.state_names(), (std::vector<std::string>{"P@0", "P@1/2", "P@1", "P@3/2"}));
  ASSERT_EQ(sm.machine.transition_count(), 8u);
  const int expected[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  for (StateId q = 0; q < 4; ++q) {
    const Transition& forward = sm.machine.transition(2 * q);
    const Transition& turn = sm.machine.transition(2 * q + 1);
    EXPECT_EQ(forward.from, q);
    EXPECT_EQ(forward.to, q);
    EXPECT_EQ(forward.dx, expected[q][0]);
    EXPECT_EQ(forward.dy, expected[q][1]);
    EXPECT_EQ(turn.dx, 0);
    EXPECT_EQ(turn.to, (q + 1) % 4);
  }
  EXPECT_EQ(sm.max_snapping_error, 0.0);
  // The robot can walk to (3, -2) facing north.
  ReachQuery q{&sm.machine, {0, 0, 0}, {1, 3, -2}};
  EXPECT_TRUE(reach(q).reachable);
}

TEST(Stepping, RotationsByPiOver4SnapWithBoundedError) {
  const SteppingCapabilities caps = parse(R"({"postures": {"L": {"u": 0, "v": -0.2, "psi": 0}, "R": {"u": 0, "v": 0.2, "psi": "-1/8"}},
      "sequences": [{"from": "L", "to": "R", "x": 0.3, "y": 0.05, "theta": "1/4"},
                    {"from": "R", "to": "L", "x": 0.2, "y": 0, "theta": 0}],
      "initial": {"posture": "L", "theta": "0"}})");
  const double rho = 0.01;
  const SteppingMachine sm = stepping_to_machine(caps, rho);
  // Orientations 0, 1/4, ..., 7/4 for both postures.
  EXPECT_EQ(sm.machine.state_count(), 16u);
  EXPECT_EQ(sm.machine.transition_count(), 16u);
  EXPECT_GT(sm.max_snapping_error, 0.0);
  EXPECT_LE(sm.max_snapping_error, rho * std::sqrt(0.5) + 1e-12);
  // From L@1/4 the step (0.3, 0.05) rotated by pi/4 is (0.1768, 0.2475) -> (18, 25) at rho = 0.01.
  const StateId l14 = *sm.machine.find_state("L@1/4");
  bool found = false;
  for (const Transition& t : sm.machine.transitions())
    if (t.from == l14) found = found || (t.dx == 18 && t.dy == 25);
  EXPECT_TRUE(found);
}

TEST(Stepping, RejectsBadInput) {
  EXPECT_THROW(parse(R"({"postures": {}, "sequences": []})"), InputError);
  EXPECT_THROW(parse(R"({"postures": {"P": {"u": 0, "v": 0, "psi": "1/0"}}, "sequences": []})"), InputError);
  EXPECT_THROW(parse(R"({"postures": {"P": {"u": 0, "v": 0, "psi": 0}}, "sequences": [{"from": "Q", "to": "P", "x": 0, "y": 0, "theta": 0}]})"),
               InputError);
  const SteppingCapabilities ok = parse(R"({"postures": {"P": {"u": 0, "v": 0, "psi": 0}}, "sequences": []})");
  EXPECT_THROW(stepping_to_machine(ok, 0), InputError);
  try {
    parse(R"({"postures": {"P": {"u": 0, "v": 0, "psi": 0}}, "sequences": [{"from": "P", "to": "P", "x": "a", "y": 0, "theta": 0}]})");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("s.json: sequences[0].x"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace footlab::automata
