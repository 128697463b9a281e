#pragma once
// The U-turn property of Def. 2.2.4: a permutation q -> q^T of the states such that
//   1. (q^T)^T = q,
//   2. (q, x, y, q') in T  implies  (q^T, -x, -y, q'^T) in T,
//   3. q ->*_(0,0) q^T for every state q.
// Conditions 1 and 2 are checked exactly, state by state on the flat layout.
// Condition 3 is a reachability question per state, asked to the Automata I engine (smt).
// Without a given involution, search_involution looks for one satisfying 1 and 2 (see
// docs/automata-ii.md: signature pruning, then backtracking with propagation; exponential in
// the worst case, like any search for an anti-automorphism of a labelled graph).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "automata/flat_machine.hpp"
#include "automata/machine.hpp"
#include "automata/witness.hpp"

namespace footlab::automata {

using Path = std::vector<TransitionId>;  // an explicit walk: consecutive transitions
using Involution = std::vector<StateId>;

// Transitions looked up by their tuple (from, dx, dy, to), in expected O(1). When every weight
// fits in 62 bits (the common case) the index is an open-addressing table of machine integers;
// otherwise a hash map of big integers.
class TransitionIndex {
 public:
  explicit TransitionIndex(const Machine& machine);
  std::optional<TransitionId> find(StateId from, const BigInt& dx, const BigInt& dy, StateId to) const;
  // The transition (from, -dx_t, -dy_t, to): the candidate image of t under condition 2.
  std::optional<TransitionId> find_negated(StateId from, TransitionId t, StateId to) const;

 private:
  struct Key {
    StateId from, to;
    BigInt dx, dy;
    bool operator==(const Key& o) const { return from == o.from && to == o.to && dx == o.dx && dy == o.dy; }
  };
  struct Hash {
    std::size_t operator()(const Key& k) const;
  };
  std::optional<TransitionId> find_small(StateId from, std::int64_t dx, std::int64_t dy, StateId to) const;

  const Machine* machine_;
  bool small_ = true;
  std::vector<std::int64_t> dx_, dy_;  // small mode: the weights
  std::vector<std::uint32_t> slots_;   // small mode: 0 empty, else transition + 1
  std::unordered_map<Key, TransitionId, Hash> index_;  // big mode
};

// Conditions 1 and 2. On success, `image[t]` is the transition (q^T, -x, -y, q'^T) of t.
struct InvolutionCheck {
  bool ok = false;
  std::string reason;  // the first violated condition, naming states / the transition
  std::vector<TransitionId> image;
  // From the FlatMachine overload with machine-integer weights: the image by edge of the flat
  // layout (written in edge order; `image` is then empty, image_by_transition converts).
  std::vector<std::uint32_t> edge_image;
};
// Machine-integer weights: a sorted merge per state on the flat layout (no hashing); big
// weights: the hash index above.
InvolutionCheck check_involution(const Machine& machine, const Involution& involution);
InvolutionCheck check_involution(const FlatMachine& machine, const Involution& involution);
// Fills check.image from check.edge_image (no-op when image is already there).
void image_by_transition(const FlatMachine& machine, InvolutionCheck& check);

struct InvolutionSearch {
  std::optional<Involution> involution;  // satisfies conditions 1 and 2
  bool exhausted = false;                // stopped at max_nodes without an answer
  std::uint64_t nodes = 0;               // assignments tried by the backtracking
  std::size_t signature_classes = 0;     // distinct state signatures
  double seconds = 0;
};
InvolutionSearch search_involution(const Machine& machine, std::uint64_t max_nodes = 5'000'000);

// An involution from JSON {"q": "q'", ...} (every state once). A map that is not an
// involution (condition 1) is an InputError naming the offending key.
Involution involution_from_json(const Machine& machine, const support::JsonField& field);
Involution read_involution(const Machine& machine, const std::filesystem::path& path);
// The machine's own "uturn" key, validated as an involution (`where` names the file).
std::optional<Involution> machine_involution(const Machine& machine, const std::string& where);
support::Json involution_to_json(const Machine& machine, const Involution& involution);

// The image of an explicit walk under the involution: q -> q' with (x, y) becomes q^T -> q'^T
// with (-x, -y). (Compressed witnesses: involute in automata/witness.hpp.)
Path involute(const Path& path, const std::vector<TransitionId>& image);
void append(Path& to, const Path& from);

// The paths of condition 3, asked lazily (one smt query per pair {q, q^T}, cached; the path of
// q^T is the image of the path of q), kept compressed: a U-turn path may need more transitions
// than any memory holds. The empty walk when q^T = q. A state whose U-turn is unreachable is
// an InputError: the machine was said to have the U-turn property and it does not.
class UturnPaths {
 public:
  UturnPaths(const Machine& machine, Involution involution);
  const Witness& at(StateId q);
  // The explicit walk of at(q), for constructions that must follow it step by step (App. C);
  // InputError naming the state if it has more than `max_length` transitions.
  const Path& explicit_at(StateId q, std::uint64_t max_length = 1'000'000);
  bool has(StateId q) const { return cache_[q].has_value(); }
  const Involution& involution() const { return involution_; }
  const std::vector<TransitionId>& image() const { return image_; }
  std::uint64_t queries() const { return queries_; }

 private:
  const Machine* machine_;
  Involution involution_;
  std::vector<TransitionId> image_;
  std::vector<std::optional<Witness>> cache_;
  std::vector<std::optional<Path>> explicit_;
  std::uint64_t queries_ = 0;
};

// Def. 2.2.4 in full: conditions 1-2 for the given involution (or the one found by the
// search), then condition 3 state by state, each with its replayed witness.
struct UturnReport {
  bool uturn = false;
  std::optional<Involution> involution;
  std::string reason;
  bool searched = false;
  InvolutionSearch search;
  std::vector<std::optional<Witness>> witnesses;  // condition 3, per state (when checked)
  double seconds = 0;
};
UturnReport check_uturn(const Machine& machine, const std::optional<Involution>& given);
support::Json uturn_report_to_json(const Machine& machine, const UturnReport& report);

}  // namespace footlab::automata
