#include "geometry/draw.hpp"

#include <cmath>

#include "geometry/offset.hpp"

namespace footlab::geometry {

namespace {
support::Point2 p2(Vec2 v) { return {v.x, v.y}; }
}  // namespace

void draw_obstacles(support::Scene& scene, const Environment& env, const Rational* shrink_radius) {
  support::Style obstacle{support::Color{0.25, 0.25, 0.25, 1}, support::Color{0.6, 0.6, 0.6, 1}, 1.0};
  support::Style shrunk{support::Color{0.7, 0.1, 0.1, 1}, support::Color{0.9, 0.5, 0.5, 0.6}, 1.5};
  for (const auto& poly : env.polygons) {
    std::vector<support::Point2> vs;
    for (Vec2 v : poly.vertices) vs.push_back(p2(v));
    scene.polygon(vs, obstacle);
    if (!shrink_radius) continue;
    for (const auto& component : cgal_inset(poly.exact, *shrink_radius)) {
      // Fill an approximation by sampling the arcs, then stroke the exact pieces.
      std::vector<support::Point2> outline;
      for (const auto& c : component) {
        if (!c.circular) {
          outline.push_back(p2(c.source));
          continue;
        }
        double a0 = std::atan2(c.source.y - c.centre.y, c.source.x - c.centre.x);
        double a1 = std::atan2(c.target.y - c.centre.y, c.target.x - c.centre.x);
        double sweep = c.counter_clockwise ? a1 - a0 : a0 - a1;
        while (sweep < 0) sweep += 2 * M_PI;
        for (int k = 0; k < 24; ++k) {
          double a = a0 + (c.counter_clockwise ? 1 : -1) * sweep * k / 24;
          outline.push_back({c.centre.x + c.radius * std::cos(a), c.centre.y + c.radius * std::sin(a)});
        }
      }
      scene.polygon(outline, shrunk);
    }
  }
}

void draw_flea_plan(const Environment& env, const FleaPlan& plan, const std::filesystem::path& file,
                    const std::string& title) {
  support::Scene scene;
  scene.set_title(title);
  Rational radius = plan.l_max / 2;
  draw_obstacles(scene, env, &radius);
  const double r = to_double(radius);
  if (plan.found) {
    std::vector<support::Point2> path;
    for (Vec2 v : plan.disk_path) path.push_back(p2(v));
    scene.polyline(path, {support::Color{0.1, 0.3, 0.8, 1}, std::nullopt, 2.0});
    for (size_t i = 0; i < plan.jumps.size(); ++i)
      scene.circle(p2(plan.jumps[i]), r, {support::Color{0.1, 0.3, 0.8, 0.25}, std::nullopt, 0.8, 3, true});
    std::vector<support::Point2> jumps;
    for (Vec2 v : plan.jumps) jumps.push_back(p2(v));
    scene.polyline(jumps, {support::Color{0.1, 0.6, 0.2, 1}, std::nullopt, 1.2, 3, true});
    for (Vec2 v : plan.jumps) scene.point(p2(v), {support::Color{0.0, 0.5, 0.1, 1}, support::Color{0.0, 0.5, 0.1, 1}, 1, 3});
  }
  scene.point(p2(env.start_d()), {support::Color{0, 0, 0, 1}, support::Color{0, 0, 0, 1}, 1, 4});
  scene.label(p2(env.start_d()), "A", {}, 14);
  scene.point(p2(env.goal_d()), {support::Color{0, 0, 0, 1}, support::Color{0, 0, 0, 1}, 1, 4});
  scene.label(p2(env.goal_d()), "B", {}, 14);
  scene.save(file);
}

}  // namespace footlab::geometry
