#pragma once
// 3-CNF formulas (App. D): k variables v_1..v_k, K clauses of exactly 3 literals over distinct
// variables. DIMACS input; satisfiability by CaDiCaL (C++ API) and by enumeration.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace footlab::reductions {

struct Cnf3 {
  int variables = 0;                      // k
  std::vector<std::array<int, 3>> clauses;  // DIMACS literals: +i is v_i, -i is not v_i
};

using Assignment = std::vector<bool>;  // value of v_1 .. v_k at index 0 .. k-1

// DIMACS "p cnf k K" then K clauses ending in 0; comments start with 'c'. InputError (naming
// `where` and the line) unless every clause has exactly 3 literals over distinct variables in
// 1..k and the clause count matches the header.
Cnf3 parse_dimacs_3cnf(const std::string& text, const std::string& where);
Cnf3 read_dimacs_3cnf(const std::filesystem::path& path);
std::string to_dimacs(const Cnf3& formula);

bool satisfies(const Cnf3& formula, const Assignment& assignment);
bool literal_true(int literal, const Assignment& assignment);

// A satisfying assignment found by CaDiCaL (checked), or nullopt if CaDiCaL proves UNSAT.
std::optional<Assignment> solve_with_cadical(const Cnf3& formula);
// The same by trying all 2^k assignments in the order of their group number (v_i = bit i-1).
std::optional<Assignment> solve_by_enumeration(const Cnf3& formula);

// v_i = bit (i - 1) of `group` (App. D: group numbers encode assignments in binary).
Assignment assignment_of_group(int variables, std::uint64_t group);
std::uint64_t group_of_assignment(const Assignment& assignment);

}  // namespace footlab::reductions
