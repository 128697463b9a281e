#include "reductions/subset_sum_solver.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

std::optional<SubsetSumAnswer> by_dp(const SubsetSumInstance& in, std::uint64_t limit) {
  BigInt total = 0;
  for (const BigInt& a : in.items) {
    if (a < 0) return std::nullopt;
    total += a;
  }
  if (total > limit) return std::nullopt;
  SubsetSumAnswer ans;
  ans.method = "dp";
  if (in.target < 0 || in.target > total) return ans;
  const size_t n = total.get_ui(), b = in.target.get_ui();
  // first_item[s]: the first item index whose addition made sum s reachable (+1; 0 = unreached).
  std::vector<std::uint32_t> first_item(n + 1, 0);
  std::vector<char> reachable(n + 1, 0);
  reachable[0] = 1;
  for (size_t i = 0; i < in.items.size(); ++i) {
    const size_t a = in.items[i].get_ui();
    for (size_t s = n; s + 1 > a && s >= a; --s) {
      if (!reachable[s] && reachable[s - a]) {
        reachable[s] = 1;
        first_item[s] = static_cast<std::uint32_t>(i + 1);
      }
      if (s == 0) break;
    }
  }
  if (!reachable[b]) return ans;
  ans.yes = true;
  ans.chosen.assign(in.items.size(), false);
  // Walk back: s was first reached by item first_item[s]-1 from s - a, reached by earlier items.
  for (size_t s = b; s != 0;) {
    const size_t i = first_item[s] - 1;
    ans.chosen[i] = true;
    s -= in.items[i].get_ui();
  }
  return ans;
}

std::optional<SubsetSumAnswer> by_gcd(const SubsetSumInstance& in) {
  BigInt g = 0;
  for (const BigInt& a : in.items) mpz_gcd(g.get_mpz_t(), g.get_mpz_t(), a.get_mpz_t());
  const bool divides = g == 0 ? in.target == 0 : mpz_divisible_p(in.target.get_mpz_t(), g.get_mpz_t()) != 0;
  if (divides) return std::nullopt;
  SubsetSumAnswer ans;
  ans.method = "gcd";
  return ans;
}

struct HalfSum {
  BigInt sum;
  std::uint64_t mask;
  bool operator<(const HalfSum& o) const { return sum < o.sum; }
};

std::vector<HalfSum> all_sums(const std::vector<BigInt>& items, size_t begin, size_t end) {
  std::vector<HalfSum> sums{{0, 0}};
  for (size_t i = begin; i < end; ++i) {
    const size_t n = sums.size();
    for (size_t k = 0; k < n; ++k)
      sums.push_back(HalfSum{sums[k].sum + items[i], sums[k].mask | (std::uint64_t{1} << (i - begin))});
  }
  return sums;
}

SubsetSumAnswer by_meet_in_the_middle(const SubsetSumInstance& in) {
  const size_t p = in.items.size(), half = p / 2;
  std::vector<HalfSum> left = all_sums(in.items, 0, half);
  std::vector<HalfSum> right = all_sums(in.items, half, p);
  std::sort(right.begin(), right.end());
  SubsetSumAnswer ans;
  ans.method = "mitm";
  for (const HalfSum& l : left) {
    const HalfSum want{in.target - l.sum, 0};
    auto it = std::lower_bound(right.begin(), right.end(), want);
    if (it != right.end() && it->sum == want.sum) {
      ans.yes = true;
      ans.chosen.assign(p, false);
      for (size_t i = 0; i < half; ++i) ans.chosen[i] = (l.mask >> i) & 1;
      for (size_t i = half; i < p; ++i) ans.chosen[i] = (it->mask >> (i - half)) & 1;
      return ans;
    }
  }
  return ans;
}

}  // namespace

SubsetSumAnswer solve_subset_sum(const SubsetSumInstance& in, const SubsetSumSolverLimits& limits) {
  if (auto a = by_dp(in, limits.dp_limit)) return *a;
  if (auto a = by_gcd(in)) return *a;
  if (in.items.size() <= limits.mitm_max_items) return by_meet_in_the_middle(in);
  throw InputError("subset-sum", "instance too large for the independent solver (" +
                                     std::to_string(in.items.size()) + " items, large numbers, no gcd obstruction)");
}

}  // namespace footlab::reductions
