#pragma once
// 2-counter machines of §2.1 (Def. 2.2.1): finite states, transitions (q, x, y, q') that add
// (x, y) in Z^2 to two unbounded counters, no zero tests (a Z-VASS / blind 2-counter machine).
// Counters and weights are GMP integers, so every statement about a machine is exact.
//
// The JSON format is documented in docs/formats-automata.md:
//   {"states": ["q0", "q1"], "transitions": [["q0", "-3", "12", "q1"], ...]}
// with optional "uturn" (state -> state, Def. 2.2.4) and "guards" (kept verbatim here; their
// meaning belongs to the modules that decide reachability with guards, §2.3).
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "support/bigint.hpp"
#include "support/json.hpp"

namespace footlab::automata {

using support::BigInt;
using StateId = std::size_t;
using TransitionId = std::size_t;

// (from, dx, dy, to): from configuration (from, x, y) to (to, x + dx, y + dy).
struct Transition {
  StateId from = 0;
  StateId to = 0;
  BigInt dx, dy;
};

class Machine {
 public:
  // Adds a state; InputError(where, ...) if the name is empty or already used.
  StateId add_state(const std::string& name, const std::string& where = "state");
  // Adds a transition between existing states (InternalError on a bad id).
  TransitionId add_transition(StateId from, BigInt dx, BigInt dy, StateId to);

  std::size_t state_count() const { return names_.size(); }
  std::size_t transition_count() const { return transitions_.size(); }
  const std::string& state_name(StateId q) const { return names_.at(q); }
  const std::vector<std::string>& state_names() const { return names_; }
  std::optional<StateId> find_state(const std::string& name) const;
  const Transition& transition(TransitionId t) const { return transitions_.at(t); }
  const std::vector<Transition>& transitions() const { return transitions_; }

  // Outgoing transitions of every state (ids into transitions()), in insertion order.
  std::vector<std::vector<TransitionId>> outgoing() const;

  // The optional U-turn map q -> q^T of Def. 2.2.4, as given in the file (not checked here
  // against the three conditions of the definition: that is a question about the machine).
  std::optional<std::vector<StateId>> uturn;
  // The optional "guards" value of the file, verbatim (null when absent).
  support::Json guards;

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, StateId> index_;
  std::vector<Transition> transitions_;
};

// A configuration (q, x, y) of §2.1.
struct Configuration {
  StateId state = 0;
  BigInt x, y;
  bool operator==(const Configuration&) const = default;
};

// Reads a machine from JSON; every error is an InputError naming the JSON path
// ("m.json: transitions[3][1]"): unknown or duplicate state names, non-integers, wrong arity.
Machine machine_from_json(const support::JsonField& root);
Machine read_machine(const std::filesystem::path& path);
support::Json machine_to_json(const Machine& machine);  // integers as decimal strings
void write_machine(const std::filesystem::path& path, const Machine& machine);  // atomic

// "q,x,y" (x, y decimal integers of any length) -> configuration; InputError naming `where`.
Configuration parse_configuration(const Machine& machine, const std::string& text, const std::string& where);
std::string format_configuration(const Machine& machine, const Configuration& c);  // "q,x,y"
support::Json configuration_to_json(const Machine& machine, const Configuration& c);  // ["q","x","y"]
Configuration configuration_from_json(const Machine& machine, const support::JsonField& field);

}  // namespace footlab::automata
