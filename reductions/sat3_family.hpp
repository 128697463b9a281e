#pragma once
// Test families of 3-CNF formulas for the claim thm-2.4 (App. D).
#include <cstdint>
#include <vector>

#include "reductions/sat3_cnf.hpp"

namespace footlab::reductions {

// Every formula over v1, v2, v3 made of 1..max_clauses distinct clauses, one per orbit of the
// 48 symmetries (variable permutations and sign flips). Each clause uses all three variables
// (App. D's clauses have 3 literals over distinct variables), so a clause is a sign pattern.
std::vector<Cnf3> three_variable_formulas_up_to_symmetry(int max_clauses);

// The 8 clauses over v1, v2, v3 with every sign pattern: unsatisfiable.
Cnf3 all_sign_patterns();

// K clauses drawn uniformly: 3 distinct variables of 1..k, each sign a fair coin.
Cnf3 random_3cnf(int variables, int clauses, std::uint64_t seed);

}  // namespace footlab::reductions
