#pragma once
// An independent SUBSET-SUM solver, used to check Thm 2.2.1 against the machine's answer.
// It shares no code with the automata engines:
//  - dynamic programming over reachable sums (a bitset) when every item is non-negative and
//    the total is at most `dp_limit`;
//  - otherwise a modular certificate: if g = gcd(items) does not divide b, the answer is no;
//  - otherwise meet-in-the-middle (exact big integers): both halves' subset sums, one sorted,
//    the other looked up, for p <= `mitm_max_items`.
// Instances that none of these fit are an InputError (the solver does not guess).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "reductions/subset_sum.hpp"

namespace footlab::reductions {

struct SubsetSumAnswer {
  bool yes = false;
  std::vector<bool> chosen;  // a solution when yes
  std::string method;        // "dp", "gcd", "mitm"
};

struct SubsetSumSolverLimits {
  std::uint64_t dp_limit = 1u << 22;
  std::size_t mitm_max_items = 36;
};

SubsetSumAnswer solve_subset_sum(const SubsetSumInstance& instance, const SubsetSumSolverLimits& limits = {});

}  // namespace footlab::reductions
