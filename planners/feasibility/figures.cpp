#include "planners/feasibility/figures.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "planners/feasibility/parameter_space.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::feasibility {

namespace {
constexpr double kDeg = std::numbers::pi / 180;

void draw_box(support::Scene& scene) {
  scene.box({kXMin, kYMin}, {kXMax, kYMax}, {support::Color{0.5, 0.5, 0.5, 1}, std::nullopt, 1.0});
  scene.point({0, 0}, {std::nullopt, support::Color{0, 0, 0, 1}, 1, 4});
  scene.label({0.005, 0.005}, "stable (right) foot", {}, 11);
}
}  // namespace

void draw_region(const approx::CompiledApproximation& f, const Region& region, const std::filesystem::path& path) {
  support::Scene scene;
  const auto& pts = f.data().sample_points;
  const auto& vals = f.data().sample_values;
  std::size_t drawn = 0;
  for (std::size_t k = 0; k < vals.size() && drawn < 20000; ++k) {
    if (!region.contains({pts[4 * k], pts[4 * k + 1]})) continue;
    const support::Color c = vals[k] > 0 ? support::Color{0.1, 0.6, 0.2, 0.5} : support::Color{0.85, 0.1, 0.1, 0.5};
    scene.point({pts[4 * k + 2], pts[4 * k + 3]}, {std::nullopt, c, 1, 1.2});
    ++drawn;
  }
  std::vector<support::Point2> poly;
  for (const auto& v : region.vertices) poly.push_back({v.x(), v.y()});
  scene.polygon(poly, {support::Color{0, 0, 0.8, 1}, support::Color{0.2, 0.3, 1, 0.15}, 2.5});
  draw_box(scene);
  scene.set_view({kXMin - 0.02, -0.02}, {kXMax + 0.02, kYMax + 0.02});
  scene.set_title("Fig. 3.7: the linear region (blue) over the landings of samples starting in it");
  scene.save(path, 900);
}

support::Json OrientationStudy::to_json() const {
  support::Json list = support::Json::array();
  for (std::size_t i = 0; i < pairs.size(); ++i)
    list.push_back({{"theta_i_deg", pairs[i].first}, {"theta_f_deg", pairs[i].second}, {"area_m2", area[i]},
                    {"difference_from_0_0_m2", difference[i]}, {"relative_difference", area[0] > 0 ? difference[i] / area[0] : 0.0}});
  return {{"pairs", list}, {"box_area_m2", area_of_box}};
}

OrientationStudy orientation_contours(const StepEvaluator& evaluator, Placement start, double cell, int jobs,
                                      const std::filesystem::path& path) {
  OrientationStudy s;
  s.pairs = {{0, 0}, {-5, -5}, {-5, 5}, {5, -5}, {5, 5}};
  const int nx = static_cast<int>(std::lround((kXMax - kXMin) / cell)) + 1;
  const int ny = static_cast<int>(std::lround((kYMax - kYMin) / cell)) + 1;
  const std::size_t per = static_cast<std::size_t>(nx * ny);
  std::vector<char> ok(per * s.pairs.size());
  support::parallel_for(ok.size(), jobs, [&](std::size_t i) {
    const auto& [ti, tf] = s.pairs[i / per];
    const int c = static_cast<int>(i % per), ix = c % nx, iy = c / nx;
    const StepGeometry step{{start.x, start.y, ti * kDeg}, {kXMin + ix * cell, kYMin + iy * cell, tf * kDeg}};
    ok[i] = evaluator.evaluate(step).f_sigma > 0;
  });
  support::Scene scene;
  draw_box(scene);
  const double cell_area = cell * cell;
  s.area_of_box = cell_area * static_cast<double>(per);
  for (std::size_t p = 0; p < s.pairs.size(); ++p) {
    const char* grid = &ok[p * per];
    double area = 0, diff = 0;
    const support::Style style{support::palette(p), std::nullopt, 2.0};
    for (int iy = 0; iy < ny; ++iy)
      for (int ix = 0; ix < nx; ++ix) {
        const int c = iy * nx + ix;
        area += grid[c] ? cell_area : 0;
        diff += grid[c] != ok[c] ? cell_area : 0;
        const double x = kXMin + ix * cell, y = kYMin + iy * cell, h = cell / 2;
        // Contour segments: the edges between a feasible cell and an infeasible one (or the box's edge).
        if (!grid[c]) continue;
        if (ix + 1 == nx || !grid[c + 1]) scene.polyline({{x + h, y - h}, {x + h, y + h}}, style);
        if (ix == 0 || !grid[c - 1]) scene.polyline({{x - h, y - h}, {x - h, y + h}}, style);
        if (iy + 1 == ny || !grid[c + nx]) scene.polyline({{x - h, y + h}, {x + h, y + h}}, style);
        if (iy == 0 || !grid[c - nx]) scene.polyline({{x - h, y - h}, {x + h, y - h}}, style);
      }
    s.area.push_back(area);
    s.difference.push_back(diff);
    char caption[48];
    std::snprintf(caption, sizeof caption, "(%g, %g) deg", s.pairs[p].first, s.pairs[p].second);
    scene.label({kXMin + 0.01, kYMax + 0.045 - 0.012 * static_cast<double>(p)}, caption,
                {support::palette(p), std::nullopt, 1}, 11);
  }
  scene.point({start.x, start.y}, {std::nullopt, support::Color{0, 0, 0, 1}, 1, 4});
  scene.label({start.x + 0.005, start.y}, "swing foot start", {}, 11);
  scene.set_view({kXMin - 0.02, -0.02}, {kXMax + 0.02, kYMax + 0.06});
  scene.set_title("Fig. 3.6: feasible landing region from a fixed start, orientations (theta_i, theta_f)");
  scene.save(path, 900);
  return s;
}

}  // namespace footlab::planners::feasibility
