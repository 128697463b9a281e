#include "automata/uturn_random.hpp"

#include <algorithm>

#include "support/error.hpp"

namespace footlab::automata {

std::string to_string(Obstruction o) {
  switch (o) {
    case Obstruction::none: return "none";
    case Obstruction::parity_x: return "parity_x";
    case Obstruction::gcd_x: return "gcd_x";
    case Obstruction::second_counter: return "second_counter";
    case Obstruction::unreachable: return "unreachable";
  }
  return "?";
}

namespace {
std::int64_t floor_mod(std::int64_t a, std::int64_t m) { return ((a % m) + m) % m; }

class Builder {
 public:
  Builder(const RandomUturnSpec& spec, support::Rng& rng) : spec_(spec), rng_(rng) {
    const std::size_t n = std::max<std::size_t>(spec.states, 1);
    for (std::size_t i = 0; i < n; ++i) {
      std::string name = "q";
      name += std::to_string(i);
      m_.add_state(name);
    }
    // A random involution over a random order.
    std::vector<StateId> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    shuffle(order);
    inv_.assign(n, 0);
    for (std::size_t i = 0; i < n;) {
      if (i + 1 == n || rng_.coin(spec.fixed_point_probability)) {
        inv_[order[i]] = order[i];
        i += 1;
      } else {
        inv_[order[i]] = order[i + 1];
        inv_[order[i + 1]] = order[i];
        i += 2;
      }
    }
    potential_.assign(n, 0);
    for (StateId q = 0; q < n; ++q)
      if (inv_[q] >= q) potential_[q] = potential_[inv_[q]] = static_cast<std::int64_t>(rng_.below(2));
    gcd_ = rng_.coin(0.5) ? 3 : 5;
    modulus_ = rng_.coin(0.5) ? 2 : 3;
    slope_ = static_cast<std::int64_t>(rng_.below(static_cast<std::uint64_t>(modulus_)));
  }

  RandomUturnMachine build() {
    const std::size_t n = m_.state_count();
    std::vector<StateId> order(n);
    for (std::size_t i = 0; i < n; ++i) order[i] = i;
    shuffle(order);
    for (std::size_t i = 0; i < n && n > 1; ++i) add_pair(order[i], order[(i + 1) % n]);
    for (std::size_t i = 0; i < spec_.transitions; ++i) add_pair(rng_.below(n), rng_.below(n));
    for (StateId q = 0; q < n; ++q) {
      if (inv_[q] <= q) continue;
      if (rng_.coin(spec_.direct_uturn_probability)) {
        add_with_image(q, 0, 0, inv_[q]);
      } else {
        const StateId r = rng_.below(n);
        auto [dx, dy] = weights(q, r);
        add_with_image(q, dx, dy, r);
        add_with_image(r, -dx, -dy, inv_[q]);
      }
    }
    if (spec_.obstruction == Obstruction::unreachable) {
      const StateId z = m_.add_state("z");
      inv_.push_back(z);
      const StateId q = rng_.below(n);
      auto [dx, dy] = weights(q, q);
      m_.add_transition(z, dx, dy, q);
      m_.add_transition(z, -dx, -dy, inv_[q]);
    }
    m_.uturn = inv_;
    return RandomUturnMachine{std::move(m_), std::move(inv_), spec_.obstruction};
  }

 private:
  void shuffle(std::vector<StateId>& v) {
    for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng_.below(i)]);
  }
  // Weights of a transition from -> to respecting the planted obstruction.
  std::pair<std::int64_t, std::int64_t> weights(StateId from, StateId to) {
    const std::int64_t w = spec_.max_weight;
    std::int64_t dx = rng_.between(-w, w), dy = rng_.between(-w, w);
    switch (spec_.obstruction) {
      case Obstruction::parity_x:
        if (floor_mod(dx - (potential_[to] - potential_[from]), 2) != 0) dx += dx < w ? 1 : -1;
        break;
      case Obstruction::gcd_x: dx *= gcd_; break;
      case Obstruction::second_counter: dy = slope_ * dx + modulus_ * rng_.between(-w, w); break;
      default: break;
    }
    return {dx, dy};
  }
  void add_pair(StateId from, StateId to) {
    auto [dx, dy] = weights(from, to);
    add_with_image(from, dx, dy, to);
  }
  void add_with_image(StateId from, std::int64_t dx, std::int64_t dy, StateId to) {
    m_.add_transition(from, dx, dy, to);
    const bool self_image = inv_[from] == from && inv_[to] == to && dx == 0 && dy == 0;
    if (!self_image) m_.add_transition(inv_[from], -dx, -dy, inv_[to]);
  }

  const RandomUturnSpec& spec_;
  support::Rng& rng_;
  Machine m_;
  Involution inv_;
  std::vector<std::int64_t> potential_;
  std::int64_t gcd_ = 3, modulus_ = 2, slope_ = 0;
};
}  // namespace

RandomUturnMachine random_uturn_machine(const RandomUturnSpec& spec, support::Rng& rng) {
  return Builder(spec, rng).build();
}

namespace {
BigInt huge(support::Rng& rng) {
  BigInt v = 0;
  for (int i = 0; i < 4; ++i) v = v * BigInt("18446744073709551616") + BigInt(std::to_string(rng.next()));
  return rng.coin(0.5) ? BigInt(-v) : v;
}
}  // namespace

UniversalTrial universal_trial(std::uint64_t seed) {
  support::Rng rng(seed);
  RandomUturnSpec spec;
  spec.states = 3 + rng.below(5);
  spec.transitions = 3 + rng.below(8);
  spec.max_weight = 1 + static_cast<std::int64_t>(rng.below(3));
  const std::uint64_t pick = rng.below(8);
  spec.obstruction = pick < 4 ? Obstruction::none : static_cast<Obstruction>(pick - 3);
  UniversalTrial trial{random_uturn_machine(spec, rng), {}};
  for (Configuration& target : trial.targets) {
    target.state = rng.below(trial.random.machine.state_count());
    target.x = huge(rng);
    target.y = huge(rng);
  }
  return trial;
}

}  // namespace footlab::automata
