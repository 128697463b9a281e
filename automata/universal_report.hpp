#pragma once
// The answer of `footlab 2cm universal` as one document, shared by the CLI and the Python module:
// the U-turn conditions 1-2 of Def. 2.2.4 checked on the given involution (or one searched
// for), then Thm 2.2.2's decision (App. A) and, on request, a replayed witness to one target.
#include <optional>
#include <string>

#include "automata/universal.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata {

struct UniversalQuery {
  const Machine* machine = nullptr;
  StateId source = 0;                      // q0
  std::optional<Involution> involution;    // none: searched for
  std::string involution_source = "search";  // recorded as "involution_source"
  std::optional<Configuration> target;     // a witness to it is built (the machine must be universal)
};

struct UniversalReport {
  support::Json doc;  // {"universal", "uturn", "reason", ..., "witness"?}
  std::optional<Witness> witness;
};

// InputError naming `target_where` if a target is asked of a machine that is not universal.
UniversalReport universal_report(const UniversalQuery& query, const std::string& target_where = "--witness");

}  // namespace footlab::automata
