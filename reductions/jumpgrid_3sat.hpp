#pragma once
// 3-SAT -> the 2D discrete jump shortest path problem (§2.4, App. D), and decoding of an optimal
// path back to an assignment. Construction and proof: docs/reduction-3sat.md.
//
// It rests on the reference lemma: when G - S = (4a, -4b) with a, b >= 0, every path has at
// least ref = a + b jumps, and exactly ref iff it is a monotone (right/down) walk of jumps of
// length 4 on S + 4Z^2. The layout (jumpgrid_3sat_layout.hpp) gives every assignment lanes of
// three slots; one sieve per clause, made of thin slanted strips, blocks every point of the
// reference lattice at the moment a lane meets it except the slots of the literals the lane makes
// true. Between sieves a walker can reach any slot of its lane (delay levelling) but no other
// lane. So distance = ref iff some lane passes every sieve, iff the formula is satisfiable.
// Size: 1 + M_c (1/m_a + 1/m_b + 1/m_c) polygons per clause, 4 vertices each.
#include <cstdint>
#include <optional>

#include "reductions/jumpgrid_3sat_layout.hpp"
#include "reductions/jumpgrid_instance.hpp"
#include "reductions/sat3_cnf.hpp"

namespace footlab::reductions {

JumpInstance reduce_3sat_to_jumpgrid(const Cnf3& formula);

// The exact counts of the layout: per clause c over variables with moduli a, b, c (primes),
// 1 + bc + ac + ab strips (one more than its open slots), each a parallelogram.
std::uint64_t expected_polygon_count(const Cnf3& formula);
std::uint64_t expected_vertex_count(const Cnf3& formula);  // 4 per polygon

// Reference-lattice coordinates of a point (t = X + Z, u = X - Z, S at (0, 0)); nullopt if the
// point is not on S + 4Z^2.
struct TimePosition {
  std::int64_t t = 0, u = 0;
};
std::optional<TimePosition> time_position(const JumpInstance& instance, const LatticePoint& p);
LatticePoint lattice_point(const JumpInstance& instance, const TimePosition& tu);

struct DecodedPath {
  std::int64_t lane = 0;
  std::vector<std::int64_t> slots;  // per clause (formula order): the slot the path went through
  std::vector<LatticePoint> crossings;  // per sieve (time order): where the path met it
  Assignment assignment;
  bool satisfies = false;
};

// Reads the lane an optimal path of length ref went through at every sieve; nullopt if the path
// is longer than ref, or (which the construction excludes) leaves the reference lattice, crosses
// a sieve off its slots or changes lanes.
std::optional<DecodedPath> decode_path(const JumpInstance& instance, const Cnf3& formula,
                                       const std::vector<LatticePoint>& path);

}  // namespace footlab::reductions
