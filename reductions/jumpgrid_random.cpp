#include "reductions/jumpgrid_random.hpp"

#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {

JumpInstance random_jump_instance(const RandomJumpOptions& o, std::uint64_t seed) {
  ensure(o.tile >= 3 && o.width >= 2 && o.height >= 2, "random_jump_instance: tile >= 3 and a box of 2x2 at least");
  support::Rng rng(seed);
  JumpInstance instance;
  instance.start = {0, 0};
  instance.goal = {o.width - 1, o.height - 1};
  for (std::int64_t ty = 0; (ty + 1) * o.tile < o.height; ++ty)
    for (std::int64_t tx = 0; (tx + 1) * o.tile < o.width; ++tx) {
      if (!rng.coin(o.density)) continue;
      // Corners strictly inside the tile: coordinates in [lo + 1, lo + tile - 1].
      const std::int64_t x0 = tx * o.tile + 1, y0 = ty * o.tile + 1, span = o.tile - 2;
      std::int64_t ax = x0 + rng.between(0, span), bx = x0 + rng.between(0, span);
      std::int64_t ay = y0 + rng.between(0, span), by = y0 + rng.between(0, span);
      if (ax > bx) std::swap(ax, bx);
      if (ay > by) std::swap(ay, by);
      if (ax == bx || ay == by) continue;  // degenerate: no area
      if (rng.coin(0.5)) {
        instance.polygons.push_back({{ax, ay}, {bx, ay}, {bx, by}, {ax, by}});
      } else {
        const LatticePoint apex{x0 + rng.between(0, span), by};
        if (apex.x == ax && apex.y == ay) continue;
        LatticePolygon t{{ax, ay}, {bx, ay}, apex};
        if (orientation(t[0], t[1], t[2]) == 0) continue;
        instance.polygons.push_back(std::move(t));
      }
    }
  validate_instance(instance, "random instance");
  return instance;
}

}  // namespace footlab::reductions
