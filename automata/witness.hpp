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
//
// Witnesses are composed without expansion (concatenate, involute, repeat below): the U-turn
// paths of Def. 2.2.4 and the closed walks of App. A are built that way, so that a witness
// for a target 2^256 away has a size polynomial in the machine and in the target's bits.
#include <cstdint>
#include <filesystem>
#include <string>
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

// The compressed form of an explicit walk (no cycles).
Witness witness_of_walk(std::vector<TransitionId> walk);
// `first` then `second` (second must start where first ends): walks concatenated, the cycles
// of `second` moved by |first.walk|.
void append(Witness& first, const Witness& second);
// The image under a map of transitions (the involution of Def. 2.2.4 maps (q, x, y, q') to
// (q^T, -x, -y, q'^T)): applied to the walk and to every cycle.
Witness involute(const Witness& witness, const std::vector<TransitionId>& image);
// A closed witness (ends where it starts) repeated k >= 1 times, compressed: one copy of the
// walk, its own cycles with counts multiplied by k, and the bare walk (its cycles removed,
// still closed) inserted before it k - 1 times. Expanded, this is a reordering of the k copies
// (every inserted cycle is closed at the state where it is inserted), with the same
// displacement k x (walk + cycles). Size: that of `closed` plus one cycle.
Witness repeat(const Witness& closed, const BigInt& k);
// The explicit walk; InputError naming `what` if it would have more than `max_length`
// transitions (nothing is allocated beyond the limit).
std::vector<TransitionId> expand(const Witness& witness, std::uint64_t max_length, const std::string& what);

// JSON: {"walk": [[from, x, y, to], ...], "cycles": [{"at": p, "repeat": "n", "cycle": [...]}]}.
// Transitions are written as tuples so that a witness can be read without the ids; reading
// maps each tuple to a transition of the machine (InputError naming the JSON path if absent).
support::Json witness_to_json(const Machine& machine, const Witness& witness);
support::Json walk_to_json(const Machine& machine, const std::vector<TransitionId>& walk);  // [[from, x, y, to], ...]
Witness witness_from_json(const Machine& machine, const support::JsonField& field);
// A witness file of `2cm check --witness`: a bare witness, or the output of `2cm reach --json`
// (its "witness" field). InputError naming the file and the JSON path.
Witness read_witness(const Machine& machine, const std::filesystem::path& path);

}  // namespace footlab::automata
