#pragma once
// The plan of the 3-SAT -> jump grid reduction (App. D): where the lanes, their slots and the
// clause sieves go. Pure integer arithmetic; the polygons are made from it in jumpgrid_3sat.cpp.
//
// Coordinates (docs/reduction-3sat.md, "Coordinates"): on the reference lattice S + 4Z^2 a
// reference path (the lemma of App. D's "reference") moves right or down by 4 at every jump.
// With X, Z its coarse right/down coordinates, time t = X + Z grows by one per jump and the
// position u = X - Z changes by +-1: a reference path is a walker on the u-line.
//
// Lane n is the u-interval [nL, (n+1)L). Its first ten positions hold three slots (holes of two
// positions at offsets 0-1, 4-5, 8-9), one per literal of a clause; the rest is a gap. The
// assignment of lane n is read by the Chinese remainder theorem: v_i is true iff
// n mod m_i = 1 and false iff n mod m_i = 0, with m_i the i-th prime, so every assignment has
// lanes and "v_i true" is an arithmetic progression of lanes: one thin slanted strip can
// select it (App. D: "adapting the periodicity of the obstacles").
//
// Clause c is checked by a sieve of period M_c = product of the moduli of its three variables:
// lane n meets it at time time_c + floor(n / M_c), and every position of the lane is blocked
// then except the slots of its literals that lane n makes true.
#include <cstdint>
#include <vector>

#include "reductions/sat3_cnf.hpp"

namespace footlab::reductions {

inline constexpr std::int64_t kSlotCount = 3;
inline constexpr std::int64_t kSlotPitch = 4;       // slot s holds offsets 4s and 4s + 1
inline constexpr std::int64_t kSlotWindow = 10;     // offsets 0 .. 9 hold the slots
inline constexpr std::int64_t kLevellingTime = 8;   // time to go from any slot to any slot
inline constexpr int kMaxSieveVariables = 9;        // beyond, coordinates leave the 64-bit range

struct ClauseSieve {
  std::size_t clause = 0;       // index in the formula
  std::int64_t period = 0;      // M_c
  std::int64_t time = 0;        // time_c: lane n meets the sieve at time_c + floor(n / M_c)
  std::int64_t lane_lo = 0, lane_hi = 0;  // the lanes it covers: every u a walker can reach then
};

struct SieveLayout {
  std::vector<std::int64_t> moduli;  // m_i of v_{i+1}: the first k primes
  std::int64_t lanes = 0;            // N = product of the moduli: every assignment has a lane in N consecutive lanes
  std::int64_t lane_width = 0;       // L (even)
  std::int64_t lane_lo = 0, lane_hi = 0;  // lanes any sieve may cover: |u| <= T/2 + 1
  std::int64_t horizon = 0;          // T: S at (t, u) = (0, 0), G at (T, 0); ref = T
  std::vector<ClauseSieve> sieves;   // in time order (clauses sorted by period)
};

// The layout for a formula; InputError if it has no clause or too many variables.
SieveLayout plan_sieve_layout(const Cnf3& formula);

// floor(a / b) for b > 0.
std::int64_t floor_div(std::int64_t a, std::int64_t b);
// a mod m in [0, m), for m > 0.
std::int64_t residue(std::int64_t a, std::int64_t m);

// The modulus of each variable: the first k primes (m_i of v_{i+1}).
std::vector<std::int64_t> sieve_moduli(int variables);

// Time at which lane n meets sieve s, and the lane of position u.
std::int64_t sieve_time(const ClauseSieve& sieve, std::int64_t lane);
std::int64_t lane_of(const SieveLayout& layout, std::int64_t u);

// Slot s of lane n is open in the sieve of `clause` iff the literal s is true by the residues
// of n: v_i needs n mod m_i = 1, not v_i needs n mod m_i = 0.
bool slot_open(const SieveLayout& layout, const std::array<int, 3>& clause, std::int64_t slot, std::int64_t lane);

// The assignment read from lane n: v_i = (n mod m_i == 1).
Assignment assignment_of_lane(const SieveLayout& layout, std::int64_t lane);
// A lane in [-(N/2), N - N/2) whose assignment is `a` (Chinese remainder theorem).
std::int64_t lane_of_assignment(const SieveLayout& layout, const Assignment& a);

}  // namespace footlab::reductions
