#pragma once
// Configuration guards (§2.3): a configuration (q, x, y) is allowed iff phi_q(x, y) holds.
// Two kinds, both read from the machine's "guards" key (docs/formats-automata-ii.md):
//   - zero-test guards (Def. 2.3.1), a formula string of the grammar
//       phi ::= true | x=0 | y=0 | !phi | phi & phi | (phi)      (also x!=0, y!=0)
//   - finite guards (§2.3.2): a list of forbidden points, phi_q = ((x, y) not in S_q).
// A state without a key is unguarded. Guards on unknown states, malformed formulas and
// non-integer points are InputErrors naming the JSON path.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "automata/machine.hpp"
#include "automata/witness.hpp"
#include "automata/witness_check.hpp"

namespace footlab::automata {

struct GuardFormula {
  enum class Kind { truth, x_zero, y_zero, negation, conjunction };
  Kind kind = Kind::truth;
  std::vector<GuardFormula> operands;  // 1 for negation, 2 for conjunction
  bool holds(const BigInt& x, const BigInt& y) const;
  std::string str() const;
};
GuardFormula parse_guard_formula(const std::string& text, const std::string& where);

struct StateGuard {
  enum class Kind { none, formula, finite };
  Kind kind = Kind::none;
  GuardFormula formula;
  std::vector<std::pair<BigInt, BigInt>> forbidden;  // S_q, sorted, without repeats
  bool allows(const BigInt& x, const BigInt& y) const;
};

struct Guards {
  std::vector<StateGuard> of_state;  // one per state
  bool any() const;
  bool all_finite() const;  // no formula guards
  bool allows(const Configuration& c) const { return of_state.at(c.state).allows(c.x, c.y); }
  // d_obs of App. B: the least d with every forbidden point in S(d) = [-d, d]^2.
  BigInt obstacle_radius() const;
};

// `where` names the machine file; errors name "<file>: guards.<state>[i]".
Guards guards_from_json(const Machine& machine, const support::Json& guards, const std::string& where);
Guards machine_guards(const Machine& machine, const std::string& where);  // from machine.guards
support::Json guards_to_json(const Machine& machine, const Guards& guards);

// The interpreter of guarded machines: from an allowed configuration, follow the unique
// transition whose target configuration is allowed, up to `steps` transitions.
struct GuardedRun {
  std::vector<Configuration> trace;  // trace[0] = from
  std::vector<TransitionId> taken;
  enum class Stop { steps, halted, nondeterministic } stop = Stop::steps;
  std::vector<TransitionId> choices;  // enabled transitions at a nondeterministic stop
};
std::string to_string(GuardedRun::Stop stop);
GuardedRun run_guarded(const Machine& machine, const Guards& guards, const Configuration& from, std::uint64_t steps);
support::Json guarded_run_to_json(const Machine& machine, const GuardedRun& run);

// check_witness, then every configuration the expanded path visits must be allowed. Repeated
// cycles are never expanded: along c + k D (k = 0..n-1) an atom x = 0 or a forbidden point can
// hold at one k at most (or at all), so the guard is evaluated at those k and one other.
WitnessCheck check_guarded_witness(const Machine& machine, const Guards& guards, const Configuration& source,
                                   const Configuration& target, const Witness& witness);

}  // namespace footlab::automata
