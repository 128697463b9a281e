#pragma once
// The answers of `footlab jumpgrid solve` and `footlab reduce 3sat-jumpgrid`, shared by the CLI
// and the Python module: the exact minimum number of jumps (§2.4) with its path checked by the
// independent checker, and the summary of a 3-SAT formula's jump grid (App. D).
#include <string>

#include "reductions/jumpgrid_3sat.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "reductions/sat3_cnf.hpp"
#include "support/json.hpp"

namespace footlab::reductions {

// "bitset" or "queue"; InputError naming --solver otherwise.
JumpSolver parse_jump_solver(const std::string& name);

// {"solver", "jumps" (null: unreachable), "path", "path_checked", "stats", "ref"?}: the
// instance solved (`where` names it in errors) and its path checked.
support::Json solve_jump_report(const JumpInstance& instance, const std::string& solver, const std::string& where,
                                std::uint64_t max_cells = kDefaultMaxCells);

// {"variables", "clauses", "polygons", "vertices", "ref", "box_cells"} of the instance made of
// `formula` (box_cells a number, or its decimal text beyond 2^64).
support::Json jumpgrid_reduction_summary(const Cnf3& formula, const JumpInstance& instance);

}  // namespace footlab::reductions
