#pragma once
// Seeded randomness with results that do not depend on the standard library or the thread
// count: xoshiro256** seeded by splitmix64, and our own distributions on top.
#include <cstdint>

namespace footlab::support {

// The seed of stream `stream` of a computation seeded with `seed`: work item i of a parallel
// loop uses derive_seed(seed, i), so its randomness does not depend on which thread runs it.
std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream);

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  std::uint64_t next();                               // 64 uniform bits
  double uniform();                                   // in [0, 1)
  double uniform(double lo, double hi);               // in [lo, hi)
  std::uint64_t below(std::uint64_t n);               // in [0, n), n > 0, unbiased
  std::int64_t between(std::int64_t lo, std::int64_t hi);  // in [lo, hi], inclusive
  bool coin(double probability_true);
  double normal();                                    // standard normal (Box-Muller)

 private:
  std::uint64_t s_[4];
};

}  // namespace footlab::support
