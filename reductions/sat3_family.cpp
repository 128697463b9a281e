#include "reductions/sat3_family.hpp"

#include <algorithm>
#include <set>

#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {

namespace {

// Clause over v1..v3 with sign pattern bits s (bit i set: v_{i+1} negated).
std::array<int, 3> pattern_clause(int s) {
  return {(s & 1) ? -1 : 1, (s & 2) ? -2 : 2, (s & 4) ? -3 : 3};
}

// Image of a pattern under the permutation `perm` of the 3 variables and the flip mask.
int transform(int pattern, const std::array<int, 3>& perm, int flips) {
  int out = 0;
  for (int i = 0; i < 3; ++i)
    if ((pattern >> i) & 1) out |= 1 << perm[std::size_t(i)];
  return out ^ flips;
}

std::uint32_t mask_of(const std::vector<int>& patterns) {
  std::uint32_t m = 0;
  for (int p : patterns) m |= 1u << p;
  return m;
}

}  // namespace

std::vector<Cnf3> three_variable_formulas_up_to_symmetry(int max_clauses) {
  std::vector<std::array<int, 3>> perms;
  std::array<int, 3> perm{0, 1, 2};
  do perms.push_back(perm);
  while (std::next_permutation(perm.begin(), perm.end()));
  std::set<std::uint32_t> seen;
  std::vector<Cnf3> formulas;
  for (std::uint32_t subset = 1; subset < 256; ++subset) {
    const int size = __builtin_popcount(subset);
    if (size > max_clauses) continue;
    std::vector<int> patterns;
    for (int p = 0; p < 8; ++p)
      if ((subset >> p) & 1) patterns.push_back(p);
    std::uint32_t canonical = subset;
    for (const auto& pm : perms)
      for (int flips = 0; flips < 8; ++flips) {
        std::vector<int> image;
        for (int p : patterns) image.push_back(transform(p, pm, flips));
        canonical = std::min(canonical, mask_of(image));
      }
    if (!seen.insert(canonical).second) continue;
    Cnf3 f;
    f.variables = 3;
    for (int p = 0; p < 8; ++p)
      if ((canonical >> p) & 1) f.clauses.push_back(pattern_clause(p));
    formulas.push_back(std::move(f));
  }
  return formulas;
}

Cnf3 all_sign_patterns() {
  Cnf3 f;
  f.variables = 3;
  for (int p = 0; p < 8; ++p) f.clauses.push_back(pattern_clause(p));
  return f;
}

Cnf3 random_3cnf(int variables, int clauses, std::uint64_t seed) {
  ensure(variables >= 3, "random_3cnf: needs at least 3 variables");
  support::Rng rng(seed);
  Cnf3 f;
  f.variables = variables;
  for (int c = 0; c < clauses; ++c) {
    std::array<int, 3> clause{};
    for (int i = 0; i < 3; ++i) {
      int v = 0;
      do v = int(rng.between(1, variables));
      while (std::find_if(clause.begin(), clause.begin() + i, [&](int l) { return std::abs(l) == v; }) !=
             clause.begin() + i);
      clause[std::size_t(i)] = rng.coin(0.5) ? v : -v;
    }
    f.clauses.push_back(clause);
  }
  return f;
}

}  // namespace footlab::reductions
