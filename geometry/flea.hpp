#pragma once
// Flea motion planning (§6.1): a flea jumps at most l_max between landing points strictly
// outside the obstacles. Plan: the shortest weakly collision-free path of the disk of diameter
// l_max (its centre avoids the shrunk obstacles, Def. 6.1.1), then the greedy conversion of the
// disk path into jumps (Fig. 6.1 right): from the current landing point, the largest t (found by
// dichotomy) such that a free point of the disk s(t) is within one jump.
#include <cstddef>
#include <vector>

#include "geometry/environment.hpp"
#include "geometry/rational.hpp"
#include "geometry/vec2.hpp"

namespace footlab::geometry {

// A piece [t0, t1] of segment `segment` of the disk path, with a free point within radius of
// the disk centre at both ends, hence (convexity) within radius of every centre in between:
// every disk of the piece contains a collision-free flea configuration.
struct CoverPiece {
  std::size_t segment = 0;
  double t0 = 0, t1 = 0;
  Vec2 witness;
};

struct FleaPlan {
  bool found = false;
  Rational l_max;
  std::vector<Vec2> disk_path;       // centre polyline, start to goal
  double length = 0;                 // its length
  std::vector<Vec2> jumps;           // landing points, start to goal
  std::vector<CoverPiece> cover;     // certificate that disk_path is weakly collision-free
  double lower_bound_length = 0;     // shortest weakly collision-free disk path (exact radius)
  std::size_t lower_bound_jumps = 0; // ceil(lower_bound_length / l_max): no flea does better
  std::size_t graph_nodes = 0, edges_tested = 0;
};

struct FleaOptions {
  // The centre path is planned among P'(ρ) with ρ = (1 - margin) l_max / 2, so that it stays
  // strictly clear of the exact shrunk obstacles and the certificate has room.
  double margin = 1e-6;
};

FleaPlan plan_flea(const Environment& env, const Rational& l_max, const FleaOptions& options = {});

// The separate, simple checker: each jump |f_{i+1} - f_i| <= l_max, each landing point strictly
// outside every obstacle, first/last landing point = start/goal, the cover pieces chain over the
// whole disk path with witnesses free and within l_max/2 of the piece ends — all exact. Returns
// an empty string when everything holds, else the first failure.
std::string check_flea_plan(const Environment& env, const FleaPlan& plan);
// Jumps alone (used for lattice solutions too).
std::string check_jumps(const Environment& env, const Rational& l_max, const std::vector<Vec2>& jumps);

// Breadth-first search over landing points of the lattice spacing·Z² (plus start and goal),
// jumps <= l_max: the fewest jumps of a lattice-restricted flea; 0 if none exists within the
// bounding box of the environment grown by l_max. The spacing is the largest power of two not
// above l_max / per_jump, so that lattice points are exact doubles and every jump is decided
// exactly. The jumps are returned in `path`.
std::size_t lattice_flea_optimum(const Environment& env, const Rational& l_max, int per_jump, std::vector<Vec2>* path);

}  // namespace footlab::geometry
