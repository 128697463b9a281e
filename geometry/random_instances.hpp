#pragma once
// Random instances for the claims and tests of Chapter 6. Every instance is validated like
// an input file (simple, pairwise disjoint obstacles; free start and goal; feasible steps).
#include <cstdint>

#include "geometry/environment.hpp"
#include "geometry/phi.hpp"
#include "support/rng.hpp"

namespace footlab::geometry {

// A star-shaped simple polygon about `centre` (radii in [0.4, 1] * size), vertices rounded to
// multiples of 1/1000 (exact rationals).
std::vector<RationalPoint> random_star_polygon(support::Rng& rng, Vec2 centre, double size, int vertices);

struct FleaInstance {
  Environment env;
  Rational l_max;
};
// A field [0, width] x [0, height] with up to `obstacles` star polygons, start on the left edge,
// goal on the right edge; l_max in [0.6, 1.6] (multiples of 1/100).
FleaInstance random_flea_instance(std::uint64_t seed, double width = 10, double height = 6, int obstacles = 7);

// Obstacles scattered over [lo, hi], each kept only if it is disjoint from the others and from
// every foot disk in `keep_free` (centres, radius).
Environment random_obstacles_around(support::Rng& rng, Vec2 lo, Vec2 hi, int count, double size,
                                    const std::vector<Vec2>& keep_free, const Rational& foot_radius);

// A random feasible walk: Def. 6.2.2 steps with their witnesses (model.interior false) or
// Def. 6.5.1 steps (model.interior true), alternating the swing foot, heading roughly along +x.
StepPlan random_walk(const SteppingModel& model, support::Rng& rng, int steps);

// A stance with both feet in the parts of `config` (depth >= min_depth) and orientations within
// `spread` of the configuration's, acceptable for the model; empty if rejection sampling fails.
std::optional<Stance> random_stance_in(const SteppingModel& model, support::Rng& rng, const PhiConfig& config,
                                       double min_depth, double spread);

}  // namespace footlab::geometry
