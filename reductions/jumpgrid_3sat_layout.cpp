#include "reductions/jumpgrid_3sat_layout.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <string>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

std::int64_t modulus_of(const SieveLayout& layout, int literal) { return layout.moduli[std::size_t(std::abs(literal) - 1)]; }

std::int64_t ceil_div(std::int64_t a, std::int64_t b) { return -floor_div(-a, b); }

// Bounds of f(n) = floor(n / b) - floor(n / a) over lo <= n <= hi, from
// n/b - n/a - 1 < f(n) < n/b - n/a + 1 at the two ends (the middle term is linear in n).
struct Range {
  std::int64_t lo, hi;
};
Range floor_difference_bounds(std::int64_t a, std::int64_t b, std::int64_t lo, std::int64_t hi) {
  Range r{INT64_MAX, INT64_MIN};
  for (std::int64_t n : {lo, hi}) {
    const std::int64_t num = n * (a - b), den = a * b;  // n/b - n/a = n (a - b) / (a b)
    r.lo = std::min(r.lo, floor_div(num - den, den) + 1);
    r.hi = std::max(r.hi, ceil_div(num + den, den) - 1);
  }
  return r;
}

// The largest |u| of the slots of lane n: a walker must have time for it from S and to G.
std::int64_t slot_reach(std::int64_t lane, std::int64_t width) {
  return std::max(std::abs(lane * width), std::abs(lane * width + kSlotWindow - 1));
}

struct Timing {
  std::vector<std::int64_t> times;
  std::int64_t horizon = 0;
  std::int64_t max_interval = 0;  // the longest time a lane has between consecutive sieves
};

// Sieve times for lane width L over lanes [lo, hi], assignment lanes [a_lo, a_hi].
Timing time_sieves(const std::vector<std::int64_t>& periods, std::int64_t width, std::int64_t lo, std::int64_t hi,
                   std::int64_t a_lo, std::int64_t a_hi) {
  Timing timing;
  // The first sieve late enough that every slot of every assignment lane is reachable from S.
  std::int64_t first = 0;
  for (std::int64_t n : {a_lo, a_hi}) first = std::max(first, slot_reach(n, width) - floor_div(n, periods[0]) + 1);
  timing.times.push_back(first);
  for (std::size_t c = 1; c < periods.size(); ++c) {
    // Lane n has time_c - time_{c-1} + f(n) between the two sieves, f as above.
    const Range f = floor_difference_bounds(periods[c - 1], periods[c], lo, hi);
    timing.times.push_back(timing.times.back() + kLevellingTime - f.lo);
    timing.max_interval = std::max(timing.max_interval, kLevellingTime + f.hi - f.lo);
  }
  std::int64_t horizon = 0;
  for (std::int64_t n : {a_lo, a_hi})
    horizon = std::max(horizon, timing.times.back() + floor_div(n, periods.back()) + slot_reach(n, width) + 1);
  timing.horizon = horizon + (horizon % 2);  // even: G - S = (2T, -2T) is a multiple of 4
  return timing;
}

}  // namespace

std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && a < 0) ? q - 1 : q;
}

std::int64_t residue(std::int64_t a, std::int64_t m) { return ((a % m) + m) % m; }

std::vector<std::int64_t> sieve_moduli(int variables) {
  std::vector<std::int64_t> primes;
  for (std::int64_t p = 2; int(primes.size()) < variables; ++p)
    if (std::none_of(primes.begin(), primes.end(), [p](std::int64_t q) { return p % q == 0; })) primes.push_back(p);
  return primes;
}

std::int64_t sieve_time(const ClauseSieve& sieve, std::int64_t lane) { return sieve.time + floor_div(lane, sieve.period); }

std::int64_t lane_of(const SieveLayout& layout, std::int64_t u) { return floor_div(u, layout.lane_width); }

bool slot_open(const SieveLayout& layout, const std::array<int, 3>& clause, std::int64_t slot, std::int64_t lane) {
  const int literal = clause[std::size_t(slot)];
  const std::int64_t m = modulus_of(layout, literal);
  const std::int64_t r = residue(lane, m);
  return literal > 0 ? r == 1 : r == 0;
}

Assignment assignment_of_lane(const SieveLayout& layout, std::int64_t lane) {
  Assignment a;
  for (std::int64_t m : layout.moduli) a.push_back(residue(lane, m) == 1);
  return a;
}

std::int64_t lane_of_assignment(const SieveLayout& layout, const Assignment& a) {
  // Chinese remainder theorem by sieving: the moduli are small primes.
  std::int64_t lane = 0, step = 1;
  for (std::size_t i = 0; i < layout.moduli.size(); ++i) {
    const std::int64_t m = layout.moduli[i], want = a[i] ? 1 : 0;
    while (residue(lane, m) != want) lane += step;
    step *= m;
  }
  const std::int64_t lo = -(layout.lanes / 2);
  return lo + residue(lane - lo, layout.lanes);
}

SieveLayout plan_sieve_layout(const Cnf3& formula) {
  if (formula.clauses.empty()) throw InputError("formula", "the formula has no clauses");
  if (formula.variables > kMaxSieveVariables)
    throw InputError("formula", "k = " + std::to_string(formula.variables) + " variables: the sieve layout needs " +
                                    "coordinates beyond 64 bits above k = " + std::to_string(kMaxSieveVariables));
  SieveLayout layout;
  layout.moduli = sieve_moduli(formula.variables);
  layout.lanes = std::accumulate(layout.moduli.begin(), layout.moduli.end(), std::int64_t{1}, std::multiplies<>());
  for (std::size_t c = 0; c < formula.clauses.size(); ++c) {
    std::int64_t period = 1;
    for (int literal : formula.clauses[c]) period *= modulus_of(layout, literal);
    layout.sieves.push_back({c, period, 0});
  }
  // Equal periods next to each other: a sieve follows one of the same slope at a constant interval.
  std::stable_sort(layout.sieves.begin(), layout.sieves.end(),
                   [](const ClauseSieve& a, const ClauseSieve& b) { return a.period < b.period; });
  std::vector<std::int64_t> periods;
  for (const auto& s : layout.sieves) periods.push_back(s.period);
  const std::int64_t a_lo = -(layout.lanes / 2), a_hi = a_lo + layout.lanes - 1;
  // Confinement needs L - 9 > (longest interval) + 1 (docs/reduction-3sat.md, "Why it works"); the
  // interval bounds depend on the lanes covered, which depend on T: iterate to the fixed point.
  std::int64_t width = kSlotWindow + 2;
  for (int attempt = 0; attempt < 64; ++attempt) {
    std::int64_t lo = a_lo, hi = a_hi;
    Timing timing;
    for (int round = 0; round < 64; ++round) {
      timing = time_sieves(periods, width, lo, hi, a_lo, a_hi);
      const std::int64_t new_lo = floor_div(-timing.horizon / 2 - 1, width), new_hi = floor_div(timing.horizon / 2 + 1, width);
      if (new_lo >= lo && new_hi <= hi) break;
      lo = std::min(lo, new_lo), hi = std::max(hi, new_hi);
    }
    const std::int64_t needed = timing.max_interval + 11 + ((timing.max_interval + 11) % 2);  // even, > interval + 10
    if (width < needed) {
      width = needed;
      continue;
    }
    layout.lane_width = width;
    layout.lane_lo = lo, layout.lane_hi = hi;
    layout.horizon = timing.horizon;
    for (std::size_t c = 0; c < layout.sieves.size(); ++c) {
      ClauseSieve& sieve = layout.sieves[c];
      sieve.time = timing.times[c];
      // A walker is at |u| <= min(t, T - t) at time t; the sieve spans the times below.
      const std::int64_t t_lo = sieve_time(sieve, lo) - 1, t_hi = sieve_time(sieve, hi) + 1;
      const std::int64_t half = timing.horizon / 2;
      const std::int64_t reach = (t_lo <= half && half <= t_hi) ? half : std::max(std::min(t_lo, timing.horizon - t_lo),
                                                                                   std::min(t_hi, timing.horizon - t_hi));
      sieve.lane_lo = std::max(lo, floor_div(-reach - 2, width) - 1);
      sieve.lane_hi = std::min(hi, floor_div(reach + 2, width) + 1);
    }
    return layout;
  }
  throw InternalError("plan_sieve_layout: the lane width did not converge");
}

}  // namespace footlab::reductions
