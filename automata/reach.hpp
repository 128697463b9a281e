#pragma once
// Reachability in a 2-counter machine (Def. 2.2.1): is (q', x', y') in Access(q, x, y)?
// After FCL: a query struct in, a result struct out.
//
//   ReachQuery q{machine, source, target};          // engine smt by default
//   ReachResult r = reach(q);                       // r.reachable, r.witness, r.stats
//
// Every "reachable" answer carries a compressed witness that check_witness
// (automata/witness_check.hpp) has replayed before reach() returns; a failing replay is an
// InternalError, never an answer.
//
// Engines:
//  - smt (exact, any integers, no bound on the path length): first an exact lattice shortcut
//    for source and target in one strongly connected component whose closed walks positively
//    span the plane (automata/lattice_reach.hpp: witness or modular certificate, both checked);
//    otherwise an existential Presburger formula over the Parikh image of the machine's paths,
//    decided by Z3 (automata/reach_smt.hpp). A Z3 "unreachable" is certified by Z3's unsat of
//    the encoding (Z3 emits no proof that we check; see docs/automata.md).
//    The smt engine can be limited (ReachQuery::budget, ::time_limit): when the limit is hit
//    the answer is "unknown" (ReachResult::unknown), never "unreachable".
//  - bfs (baseline): breadth-first search over the configurations with |x - x0|, |y - y0| <= R
//    (automata/reach_bfs.hpp). "Unreachable" from bfs means: not reachable inside the box.
#include <cstdint>
#include <optional>
#include <string>

#include "automata/machine.hpp"
#include "automata/unreachability_check.hpp"
#include "automata/witness.hpp"

namespace footlab::automata {

enum class Engine { smt, bfs };
std::string to_string(Engine engine);
Engine parse_engine(const std::string& text, const std::string& where);  // InputError if unknown

struct ReachQuery {
  const Machine* machine = nullptr;
  Configuration source, target;
  Engine engine = Engine::smt;
  // bfs only: the half-width R of the box around the source, and a cap on the number of
  // configurations stored (exceeding it is an InputError naming "--box").
  std::int64_t box = 1000;
  std::uint64_t max_configurations = 50'000'000;
  // smt only, 0 = no limit. `budget`: Z3's deterministic resource units (rlimit), summed over
  // the rounds of the cut loop: the same budget gives the same answer on every run and every
  // machine. `time_limit`: wall-clock seconds, enforced by a watchdog thread that interrupts
  // Z3 and is joined before reach() returns (not reproducible across runs, by nature).
  std::uint64_t budget = 0;
  double time_limit = 0;
};

struct ReachStats {
  Engine engine = Engine::smt;
  // What decided: "lattice" (the smt engine's exact shortcut, automata/lattice_reach.hpp),
  // "z3" (the Parikh encoding) or "bfs".
  std::string method;
  double seconds = 0;              // the whole query, witness replay included
  // smt: rounds of Z3 checks and the connectivity cuts added between them.
  std::uint64_t solver_rounds = 0;
  std::uint64_t cuts = 0;
  // bfs: configurations stored.
  std::uint64_t configurations = 0;
  // smt: Z3 resource units (rlimit) spent by the Parikh encoding's checks.
  std::uint64_t resources = 0;
};

struct ReachResult {
  bool reachable = false;
  // The limit of the query ran out first (or Z3 gave up under a limit): neither reachable nor
  // unreachable was established. Never set for a query without a limit (an InternalError then).
  bool unknown = false;
  std::string unknown_reason;
  std::optional<Witness> witness;  // present iff reachable, already replayed
  // An unreachable answer of the lattice shortcut carries a modular-potential certificate,
  // checked by check_unreachability before reach() returns; Z3's unsat answers carry none.
  std::optional<UnreachabilityCertificate> certificate;
  ReachStats stats;
};

ReachResult reach(const ReachQuery& query);

// "reachable", "unreachable" or "unknown".
std::string answer_text(const ReachResult& result);

// {"answer", "reachable" (null when unknown), "engine", "witness" (or null), "seconds", "stats", ...}.
support::Json reach_result_to_json(const Machine& machine, const ReachQuery& query, const ReachResult& result);

}  // namespace footlab::automata
