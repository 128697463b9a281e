#include "planners/discrete/distance_field_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planners/scene/render.hpp"

namespace footlab::planners::discrete {

void render_distance_field(const std::filesystem::path& path, const scene::Scene& scene, const robot::Robot& robot,
                           const DistanceField& field, const scene::Plan* plan) {
  support::Scene figure;
  char title[200];
  std::snprintf(title, sizeof title, "Distance field: %zu blocked cells of %.1f cm, %zu corners, contours every 0.5 m",
                field.blocked_cells(), 100 * field.cell(), field.corners());
  figure.set_title(title);
  scene::draw_scene(figure, scene, robot);
  // Shaded squares two cells wide (enough to read the field, a quarter of the drawing).
  double farthest = 0;
  const double h = field.cell(), step = 2 * h;
  for (double y = scene.bounds.ymin + h / 2; y < scene.bounds.ymax; y += step)
    for (double x = scene.bounds.xmin + h / 2; x < scene.bounds.xmax; x += step)
      if (const double d = field.cell_distance(x, y); std::isfinite(d)) farthest = std::max(farthest, d);
  for (double y = scene.bounds.ymin; y < scene.bounds.ymax; y += step)
    for (double x = scene.bounds.xmin; x < scene.bounds.xmax; x += step) {
      const double cx = x + step / 2, cy = y + step / 2;
      support::Style style;
      style.stroke.reset();
      if (field.blocked(cx, cy)) {
        style.fill = support::Color{0.15, 0.15, 0.2, 0.55};
      } else {
        const double d = field.cell_distance(cx, cy);
        if (!std::isfinite(d)) {
          style.fill = support::Color{0.6, 0.1, 0.1, 0.35};  // cut off from the goal
        } else {
          const double u = farthest > 0 ? d / farthest : 0;
          const bool contour = std::fmod(d, 0.5) < step * 0.75;
          style.fill = contour ? support::Color{0.1, 0.3, 0.7, 0.45} : support::Color{0.2, 0.45, 0.9, 0.08 + 0.3 * u};
        }
      }
      figure.box({x, y}, {x + step, y + step}, style);
    }
  if (plan) scene::draw_footprints(figure, plan->footprints, robot, true);
  figure.set_view({scene.bounds.xmin, scene.bounds.ymin}, {scene.bounds.xmax, scene.bounds.ymax});
  figure.save(path, 900);
}

}  // namespace footlab::planners::discrete
