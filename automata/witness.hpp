#pragma once
// Compressed witnesses of reachability. A path of a 2-counter machine may need astronomically
// many transitions (counts are big integers), so a witness is kept compressed:
//   - `walk`: an explicit walk from the source state (transition ids, consecutive states);
//   - `cycles`: closed walks inserted into `walk`, each at a position with a BigInt repetition
//     count. Position p is the configuration reached after the first p transitions of `walk`
//     (0 = the source); the cycle must start and end at the state there. Several cycles at the
//     same position run in the order listed.
// The expanded path is walk[0..p1) C1^n1 walk[p1..p2) C2^n2 ... Its length is never computed
// by expansion: automata/witness_check.hpp replays a witness by adding n x (cycle displacement).
//
// The smt engine builds `walk` as a simple source -> target path with one copy of every cycle
// of the flow decomposition spliced in (so that every cycle touches `walk`), and `cycles` holds
// the remaining repetitions. JSON format: docs/formats-automata.md.
#include <vector>

#include "automata/machine.hpp"

namespace footlab::automata {

struct CycleInsertion {
  std::size_t position = 0;            // into Witness::walk, 0..walk.size()
  std::vector<TransitionId> cycle;     // closed walk, non-empty
  BigInt repetitions;                  // >= 1
};

struct Witness {
  std::vector<TransitionId> walk;
  std::vector<CycleInsertion> cycles;  // sorted by position

  // Total length of the expanded path: |walk| + sum repetitions x |cycle| (exact).
  BigInt expanded_length() const;
};

// JSON: {"walk": [[from, x, y, to], ...], "cycles": [{"at": p, "repeat": "n", "cycle": [...]}]}.
// Transitions are written as tuples so that a witness can be read without the ids; reading
// maps each tuple to a transition of the machine (InputError naming the JSON path if absent).
support::Json witness_to_json(const Machine& machine, const Witness& witness);
Witness witness_from_json(const Machine& machine, const support::JsonField& field);

}  // namespace footlab::automata
