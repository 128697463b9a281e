#pragma once
// Small helpers shared by the automata tests.
#include <string>

#include "automata/machine.hpp"
#include "automata/witness.hpp"

namespace footlab::automata::test {

inline Machine parse_machine(const std::string& text) {
  const support::Json doc = support::parse_json(text, "m.json");
  return machine_from_json(support::JsonField(doc, "m.json"));
}

// Expands a compressed witness whose counts are small into the full transition sequence.
inline std::vector<TransitionId> expand(const Witness& w) {
  std::vector<TransitionId> path;
  size_t next = 0;
  for (size_t i = 0; i <= w.walk.size(); ++i) {
    for (; next < w.cycles.size() && w.cycles[next].position == i; ++next)
      for (BigInt k = 0; k < w.cycles[next].repetitions; ++k)
        path.insert(path.end(), w.cycles[next].cycle.begin(), w.cycles[next].cycle.end());
    if (i < w.walk.size()) path.push_back(w.walk[i]);
  }
  return path;
}

}  // namespace footlab::automata::test
