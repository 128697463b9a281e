#pragma once
// 3-SAT -> jump grid (App. D) and decoding of an optimal path back to an assignment.
//
// Layout "lanes" (docs/reduction-3sat.md): one vertical lane per assignment group g
// (0 .. 2^k - 1, v_i = bit i-1 of g, as in App. D), walls between lanes, and in lane g one
// blocker on the row of every clause that g falsifies. It rests on the reference lemma: when
// G - S = (4a, -4b) with a, b >= 0, every path has at least ref = a + b jumps, and exactly
// ref iff it is monotone (right/down) with every jump of length 4, i.e. a monotone walk on the
// points S + 4Z^2. So the distance equals ref iff some lane is free of blockers, i.e. iff the
// formula is satisfiable; otherwise it is larger. The layout uses 2^k - 1 + K 2^(k-3)
// polygons: it is exponential in k, unlike App. D's periodic strips (see the docs).
#include <cstdint>
#include <optional>

#include "reductions/jumpgrid_instance.hpp"
#include "reductions/sat3_cnf.hpp"

namespace footlab::reductions {

inline constexpr std::int64_t kLanePitch = 8;  // lattice units between consecutive lanes
inline constexpr int kMaxLaneVariables = 20;   // 2^20 lanes: about 10^6 polygons

JumpInstance reduce_3sat_to_jumpgrid(const Cnf3& formula);

// The exact counts of the layout: 2^k - 1 walls and one blocker per (group, falsified clause);
// each clause over 3 distinct variables is falsified by exactly 2^(k-3) groups.
std::uint64_t expected_polygon_count(const Cnf3& formula);
std::uint64_t expected_vertex_count(const Cnf3& formula);  // 4 per polygon

struct DecodedPath {
  std::uint64_t group = 0;
  Assignment assignment;
  bool satisfies = false;
};

// Reads the lane an optimal path of length ref went down; nullopt if the path is longer than
// ref or does not run down one lane (then it encodes no assignment).
std::optional<DecodedPath> decode_path(const JumpInstance& instance, const Cnf3& formula,
                                       const std::vector<LatticePoint>& path);

}  // namespace footlab::reductions
