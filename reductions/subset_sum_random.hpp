#pragma once
// Random SUBSET-SUM instances for Thm 2.2.1, with numbers of 8 to 256 bits and both answers:
// "planted" yes-instances (b = the sum of a random subset), random targets (mostly no for
// large numbers, decided by the independent solver), and gcd-obstructed no-instances (every
// item a multiple of 3, b not) with more items than meet-in-the-middle would handle.
#include <cstdint>
#include <string>

#include "reductions/subset_sum.hpp"

namespace footlab::reductions {

struct RandomSubsetSum {
  SubsetSumInstance instance;
  unsigned bits = 8;
  std::string kind;  // "planted", "random-target", "gcd-no"
};

// Instance i of the family (its kind and size cycle with i; randomness from `seed`).
RandomSubsetSum random_subset_sum(std::uint64_t seed, std::size_t i);

}  // namespace footlab::reductions
