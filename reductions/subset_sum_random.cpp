#include "reductions/subset_sum_random.hpp"

#include "support/rng.hpp"

namespace footlab::reductions {

namespace {
BigInt random_bits(support::Rng& rng, unsigned bits) {  // uniform in [1, 2^bits)
  BigInt r = 0;
  for (unsigned done = 0; done < bits; done += 32) {
    r <<= 32;
    r += static_cast<unsigned long>(rng.next() >> 32);
  }
  r %= BigInt(1) << bits;
  return r == 0 ? BigInt(1) : r;
}
}  // namespace

RandomSubsetSum random_subset_sum(std::uint64_t seed, std::size_t i) {
  static const unsigned kBits[] = {8, 16, 32, 64, 128, 256};
  support::Rng rng(support::derive_seed(seed, i));
  RandomSubsetSum out;
  out.bits = kBits[i % 6];
  const std::size_t kind = (i / 6) % 3;
  // Few items for large numbers: the smt engine decides these by Z3 (the machine is acyclic).
  const std::size_t p = out.bits == 8 ? 8 + rng.below(9) : 4 + rng.below(5);
  if (kind == 2) {
    out.kind = "gcd-no";
    const std::size_t q = 5 + rng.below(8);
    for (std::size_t k = 0; k < q; ++k) out.instance.items.push_back(3 * random_bits(rng, out.bits));
    BigInt b = 0;
    for (const BigInt& a : out.instance.items)
      if (rng.coin(0.5)) b += a;
    out.instance.target = b + 1 + rng.below(2);  // not a multiple of 3
    return out;
  }
  for (std::size_t k = 0; k < p; ++k) out.instance.items.push_back(random_bits(rng, out.bits));
  BigInt total = 0, planted = 0;
  for (const BigInt& a : out.instance.items) {
    total += a;
    if (rng.coin(0.5)) planted += a;
  }
  if (kind == 0) {
    out.kind = "planted";
    out.instance.target = planted;
  } else {
    out.kind = "random-target";
    BigInt b = 0;
    for (unsigned w = 0; w < out.bits + 8; w += 32) {
      b <<= 32;
      b += static_cast<unsigned long>(rng.next() >> 32);
    }
    out.instance.target = b % (total + 1);
  }
  return out;
}

}  // namespace footlab::reductions
