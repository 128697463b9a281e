#include "automata/random_machine.hpp"

#include <algorithm>

#include "support/error.hpp"
#include "support/text.hpp"

namespace footlab::automata {

BigInt random_bigint(support::Rng& rng, const BigInt& bound) {
  ensure(bound >= 0, "random_bigint: negative bound");
  const BigInt span = 2 * bound + 1;
  // 64 more random bits than the span has: the bias of the reduction is below 2^-64.
  const size_t words = mpz_sizeinbase(span.get_mpz_t(), 2) / 64 + 2;
  BigInt r = 0;
  for (size_t i = 0; i < words; ++i) {
    r <<= 64;
    r += BigInt(std::to_string(rng.next()));
  }
  return BigInt(r % span) - bound;
}

namespace {
BigInt mod(const BigInt& a, std::uint64_t m) {
  BigInt r = a % static_cast<unsigned long>(m);
  if (r < 0) r += static_cast<unsigned long>(m);
  return r;
}

// A weight in [-W, W] congruent to `residue` mod m (m <= W + 1 assumed; else any residue class).
BigInt weight_with_residue(support::Rng& rng, const BigInt& bound, std::uint64_t m, std::uint64_t residue) {
  BigInt w = random_bigint(rng, bound);
  if (m < 2) return w;
  BigInt fix = BigInt(static_cast<unsigned long>(residue)) - mod(w, m);  // in (-m, m)
  w += fix;
  if (w > bound) w -= static_cast<unsigned long>(m);
  if (w < -bound) w += static_cast<unsigned long>(m);
  return w;
}
}  // namespace

RandomMachine random_machine(const RandomMachineSpec& spec, support::Rng& rng) {
  ensure(spec.states >= 1 && spec.transitions >= spec.states, "random_machine: need |T| >= |Q| >= 1");
  ensure(spec.modulus < 2 || spec.max_weight + 1 >= spec.modulus, "random_machine: modulus above W + 1");
  RandomMachine rm;
  rm.modulus = spec.modulus;
  for (size_t q = 0; q < spec.states; ++q) rm.machine.add_state(support::numbered("q", q));
  if (spec.modulus >= 2)
    for (size_t q = 0; q < spec.states; ++q) rm.potential.push_back(rng.below(spec.modulus));
  std::vector<StateId> order(spec.states);
  for (size_t q = 0; q < spec.states; ++q) order[q] = q;
  for (size_t i = spec.states; i > 1; --i) std::swap(order[i - 1], order[rng.below(i)]);
  auto add = [&](StateId a, StateId b) {
    const std::uint64_t residue =
        spec.modulus >= 2 ? (rm.potential[b] + spec.modulus - rm.potential[a]) % spec.modulus : 0;
    BigInt dx = weight_with_residue(rng, spec.max_weight, spec.modulus, residue);
    BigInt dy = random_bigint(rng, spec.max_weight);
    rm.machine.add_transition(a, std::move(dx), std::move(dy), b);
  };
  for (size_t i = 0; i < spec.states; ++i) add(order[i], order[(i + 1) % spec.states]);
  for (size_t k = spec.states; k < spec.transitions; ++k) add(rng.below(spec.states), rng.below(spec.states));
  return rm;
}

Configuration random_walk_end(const Machine& m, const Configuration& source, std::size_t steps, support::Rng& rng) {
  const auto out = m.outgoing();
  Configuration c = source;
  for (size_t i = 0; i < steps && !out[c.state].empty(); ++i) {
    const Transition& t = m.transition(out[c.state][rng.below(out[c.state].size())]);
    c = Configuration{t.to, c.x + t.dx, c.y + t.dy};
  }
  return c;
}

Configuration drifting_walk_end(const Machine& m, const Configuration& source, const BigInt& min_distance,
                                support::Rng& rng) {
  const auto out = m.outgoing();
  Configuration c = source;
  for (size_t i = 0; i < 1'000'000 && c.x - source.x < min_distance && !out[c.state].empty(); ++i) {
    const auto& choices = out[c.state];
    TransitionId pick = choices[rng.below(choices.size())];
    if (rng.coin(0.75))
      for (TransitionId t : choices)
        if (m.transition(t).dx > m.transition(pick).dx) pick = t;
    const Transition& t = m.transition(pick);
    c = Configuration{t.to, c.x + t.dx, c.y + t.dy};
  }
  return c;
}

Configuration unreachable_target(const RandomMachine& rm, const Configuration& source, const Configuration& near,
                                 support::Rng& rng) {
  ensure(rm.modulus >= 2, "unreachable_target: the machine has no modular invariant");
  const std::uint64_t m = rm.modulus;
  // Invariant: x - r_q mod m. Pick a residue of x different from the one of every path.
  const BigInt invariant = mod(source.x - static_cast<unsigned long>(rm.potential[source.state]), m);
  Configuration t = near;
  const BigInt reachable_residue = mod(invariant + static_cast<unsigned long>(rm.potential[t.state]), m);
  const std::uint64_t shift = 1 + rng.below(m - 1);  // 1..m-1
  t.x += BigInt(static_cast<unsigned long>(shift)) + reachable_residue - mod(t.x, m);
  return t;
}

}  // namespace footlab::automata
