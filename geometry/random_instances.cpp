#include "geometry/random_instances.hpp"

#include <cmath>

#include "geometry/exact_kernel.hpp"
#include "geometry/exact_predicates.hpp"
#include "support/error.hpp"

namespace footlab::geometry {

namespace {
Rational rounded(double v, long denominator) {
  return Rational(static_cast<long>(std::llround(v * denominator)), denominator);
}

bool polygon_clear_of_disks(const std::vector<RationalPoint>& poly, const std::vector<Vec2>& centres,
                            const Rational& radius) {
  Environment single;
  single.polygons.push_back(make_polygon(poly));
  Rational r2 = radius * radius;
  for (Vec2 c : centres)
    if (!disk_free(single, exact(c), r2)) return false;
  return true;
}
}  // namespace

std::vector<RationalPoint> random_star_polygon(support::Rng& rng, Vec2 centre, double size, int vertices) {
  std::vector<double> angles;
  for (int i = 0; i < vertices; ++i) angles.push_back(2 * M_PI * (i + rng.uniform(0.1, 0.9)) / vertices);
  std::vector<RationalPoint> poly;
  for (double a : angles) {
    double radius = size * rng.uniform(0.4, 1.0);
    poly.push_back({rounded(centre.x + radius * std::cos(a), 1000), rounded(centre.y + radius * std::sin(a), 1000)});
  }
  return poly;
}

Environment random_obstacles_around(support::Rng& rng, Vec2 lo, Vec2 hi, int count, double size,
                                    const std::vector<Vec2>& keep_free, const Rational& foot_radius) {
  Environment env;
  for (int attempt = 0; attempt < 20 * count && static_cast<int>(env.polygons.size()) < count; ++attempt) {
    Vec2 c{rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)};
    int n = static_cast<int>(rng.between(3, 8));
    auto poly = random_star_polygon(rng, c, size * rng.uniform(0.5, 1.0), n);
    if (why_not_simple(poly)) continue;
    if (!polygon_clear_of_disks(poly, keep_free, foot_radius)) continue;
    Polygon candidate = make_polygon(poly);
    bool clash = false;
    for (const auto& other : env.polygons)
      if (!(candidate.hi.x < other.lo.x || other.hi.x < candidate.lo.x || candidate.hi.y < other.lo.y ||
            other.hi.y < candidate.lo.y) &&
          polygons_meet(candidate.exact, other.exact))
        clash = true;
    if (!clash) env.polygons.push_back(std::move(candidate));
  }
  return env;
}

FleaInstance random_flea_instance(std::uint64_t seed, double width, double height, int obstacles) {
  support::Rng rng(seed);
  FleaInstance inst;
  for (int attempt = 0;; ++attempt) {
    ensure(attempt < 1000, "random_flea_instance: no valid instance");
    Vec2 start{0.2, rng.uniform(0.5, height - 0.5)}, goal{width - 0.2, rng.uniform(0.5, height - 0.5)};
    Environment env = random_obstacles_around(rng, {1.2, 0.5}, {width - 1.2, height - 0.5}, obstacles, 1.4,
                                              {start, goal}, Rational(1, 100));
    env.start = {rounded(start.x, 1000), rounded(start.y, 1000)};
    env.goal = {rounded(goal.x, 1000), rounded(goal.y, 1000)};
    validate_environment(env, "random flea instance");
    inst.env = std::move(env);
    inst.l_max = rounded(rng.uniform(0.6, 1.6), 100);
    return inst;
  }
}

std::optional<Stance> random_stance_in(const SteppingModel& model, support::Rng& rng, const PhiConfig& config,
                                       double min_depth, double spread) {
  const double r = model.params.r_d();
  for (int attempt = 0; attempt < 400; ++attempt) {
    Vec2 pl = config.c + Vec2{rng.uniform(-r / 2, r / 2), rng.uniform(-r / 2, r / 2)};
    Vec2 pr = config.c + Vec2{rng.uniform(-r / 2, r / 2), rng.uniform(-r / 2, r / 2)};
    if (part_depth(model.params, config, Part::left, pl) < min_depth) continue;
    if (part_depth(model.params, config, Part::right, pr) < min_depth) continue;
    Stance s{{pl, config.theta + rng.uniform(-spread, spread)}, {pr, config.theta + rng.uniform(-spread, spread)}};
    if (in_part(model.params, config, Part::left, pl) && in_part(model.params, config, Part::right, pr) &&
        stance_acceptable(model, s))
      return s;
  }
  return std::nullopt;
}

namespace {
// One attempt; empty when a step finds no feasible continuation (the walk is then restarted).
std::optional<StepPlan> try_random_walk(const SteppingModel& model, support::Rng& rng, int steps) {
  const double r = model.params.r_d(), h = model.params.h_d();
  const double depth = 0.04 * r;
  PhiConfig w{{0, 0}, 0, 0};
  StepPlan plan;
  auto start = random_stance_in(model, rng, w, depth, 0.15);
  if (!start) return std::nullopt;
  plan.stances.push_back(*start);
  for (int k = 0; k < steps; ++k) {
    const Stance cur = plan.stances.back();
    bool move_left = k % 2 == 1;
    bool done = false;
    for (int attempt = 0; attempt < 2000 && !done; ++attempt) {
      Stance next = cur;
      FootPose& swing = move_left ? next.left : next.right;
      if (!model.interior) {
        // Def. 6.2.2: a nearby configuration of Φ still holding the support and the swing foot,
        // then a new swing position in the swing part.
        double heading = w.theta + rng.uniform(-0.35, 0.35);
        PhiConfig cand{w.c + rotate({rng.uniform(0.0, 0.3 * r), rng.uniform(-0.08, 0.08) * r}, w.theta), heading, 0};
        const Vec2 support = move_left ? cur.right.p : cur.left.p;
        Part sp = move_left ? Part::right : Part::left, wp = move_left ? Part::left : Part::right;
        if (part_depth(model.params, cand, sp, support) < depth) continue;
        if (part_depth(model.params, cand, wp, swing.p) < depth) continue;
        Vec2 p = cand.c + Vec2{rng.uniform(-r / 2, r / 2), rng.uniform(-r / 2, r / 2)};
        if (part_depth(model.params, cand, wp, p) < depth) continue;
        swing = {p, heading + rng.uniform(-0.15, 0.15)};
        if (why_step_infeasible(model, cur, next, cand).empty()) {
          plan.stances.push_back(next);
          plan.witnesses.push_back(cand);
          w = cand;
          done = true;
        }
      } else {
        // Def. 6.5.1: any swing position in the open region of the support foot, ahead.
        const FootPose& support = move_left ? cur.right : cur.left;
        Vec2 ahead{std::cos(support.theta), std::sin(support.theta)};
        Vec2 side = (move_left ? 1.0 : -1.0) * perp_left(ahead);
        double lateral = rng.uniform(h * 1.05, r * 0.95);
        double forward = rng.uniform(0.0, std::sqrt(std::max(0.0, r * r * 0.9 - lateral * lateral)));
        Vec2 p = support.p + forward * ahead + lateral * side;
        swing = {p, support.theta + rng.uniform(-0.3, 0.3)};
        // Keep a margin inside the open regions, so that certificates of finite size exist.
        const Stance& s = next;
        auto margin = [&](const FootPose& from, Vec2 to, double side) {
          Vec2 n = side * Vec2{-std::sin(from.theta), std::cos(from.theta)};
          return std::min(dot(n, to - from.p) - h, r - distance(to, from.p));
        };
        if (margin(s.left, s.right.p, -1) < 0.03 * r || margin(s.right, s.left.p, 1) < 0.03 * r) continue;
        if (why_step_infeasible(model, cur, next, std::nullopt).empty()) {
          plan.stances.push_back(next);
          done = true;
        }
      }
    }
    if (!done) return std::nullopt;
  }
  return plan;
}
}  // namespace

StepPlan random_walk(const SteppingModel& model, support::Rng& rng, int steps) {
  for (int attempt = 0; attempt < 50; ++attempt)
    if (auto plan = try_random_walk(model, rng, steps)) return *plan;
  throw InternalError("random_walk: no feasible walk found in 50 attempts");
}

}  // namespace footlab::geometry
