#include "reductions/jumpgrid_render.hpp"

#include <algorithm>

#include "support/figure.hpp"

namespace footlab::reductions {

namespace {
using support::Color;
using support::Point2;
using support::Style;

Point2 to_point(const LatticePoint& p) { return {double(p.x), double(p.y)}; }

void draw_lattice(support::Scene& scene, const JumpInstance& instance, std::int64_t xlo, std::int64_t ylo,
                  std::int64_t xhi, std::int64_t yhi) {
  Style free_style{Color{0.6, 0.6, 0.6, 1}, Color{0.6, 0.6, 0.6, 1}, 0.5, 1.0};
  Style blocked_style{Color{0.75, 0.1, 0.1, 1}, Color{0.75, 0.1, 0.1, 1}, 0.5, 1.6};
  const ObstacleIndex obstacles(instance);
  for (std::int64_t y = ylo; y <= yhi; ++y)
    for (std::int64_t x = xlo; x <= xhi; ++x) {
      const LatticePoint p{x, y};
      scene.point(to_point(p), obstacles.blocked(p) ? blocked_style : free_style);
    }
}
// For instances of `reduce 3sat-jumpgrid`: the roles of the regions of the sieve layout.
void label_sieve_layout(support::Scene& scene, const JumpInstance& instance) {
  const support::Json& c = instance.construction;
  if (!c.is_object() || c.value("layout", std::string()) != "crt-sieves") return;
  Style text;
  text.stroke = Color{0.15, 0.15, 0.15, 1};
  const double s = double(instance.goal.x - instance.start.x);  // side of the S-G square
  const double x0 = double(instance.start.x), y0 = double(instance.start.y);
  scene.label({x0 + 0.08 * s, y0 - 0.2 * s}, "splitter (free)", text, 11);
  scene.label({x0 + 0.62 * s, y0 - 0.85 * s}, "merger (free)", text, 11);
  const std::size_t sieves = c.contains("sieves") ? c["sieves"].size() : 0;
  scene.label({x0 + 0.53 * s, y0 - 0.45 * s}, std::to_string(sieves) + " clause sieves", text, 11);
}

}  // namespace

void render_jump_instance(const JumpInstance& instance, const JumpRenderOptions& options,
                          const std::filesystem::path& out) {
  support::Scene scene;
  const LatticeBox box = instance_box(instance);
  const bool lattice = box.xhi - box.xlo + 3 <= options.lattice_side_limit &&
                       box.yhi - box.ylo + 3 <= options.lattice_side_limit;
  Style obstacle{Color{0.35, 0.35, 0.45, 1}, Color{0.55, 0.6, 0.75, 0.55}, 0.8};
  for (const auto& polygon : instance.polygons) {
    std::vector<Point2> vertices;
    for (const auto& v : polygon) vertices.push_back(to_point(v));
    scene.polygon(std::move(vertices), obstacle);
  }
  if (lattice) draw_lattice(scene, instance, box.xlo - 1, box.ylo - 1, box.xhi + 1, box.yhi + 1);
  if (!options.path.empty()) {
    std::vector<Point2> line;
    for (const auto& p : options.path) line.push_back(to_point(p));
    Style path_style{Color{0.05, 0.45, 0.15, 1}, std::nullopt, 1.6};
    scene.polyline(line, path_style);
    Style landing{Color{0.05, 0.45, 0.15, 1}, Color{0.05, 0.45, 0.15, 1}, 0.5, 2.0};
    if (line.size() <= 400)  // a long path reads better as a line alone
      for (const auto& p : line) scene.point(p, landing);
  }
  Style start_style{Color{0.1, 0.3, 0.9, 1}, Color{0.1, 0.3, 0.9, 1}, 1, 4.5};
  Style goal_style{Color{0.9, 0.5, 0.0, 1}, Color{0.9, 0.5, 0.0, 1}, 1, 4.5};
  scene.point(to_point(instance.start), start_style);
  scene.point(to_point(instance.goal), goal_style);
  scene.label({double(instance.start.x) + 0.6, double(instance.start.y) + 0.6}, "S", Style{}, 13);
  scene.label({double(instance.goal.x) + 0.6, double(instance.goal.y) + 0.6}, "G", Style{}, 13);
  label_sieve_layout(scene, instance);
  scene.set_view({double(box.xlo) - 3, double(box.ylo) - 3}, {double(box.xhi) + 3, double(box.yhi) + 3});
  if (!lattice) {
    // Zoomed windows at lattice resolution (default: around S and G).
    std::vector<JumpRenderInset> insets = options.insets;
    if (insets.empty()) insets = {{instance.start, 10, "near S"}, {instance.goal, 10, "near G"}};
    for (const JumpRenderInset& inset : insets) {
      const LatticePoint& c = inset.center;
      draw_lattice(scene, instance, c.x - inset.half, c.y - inset.half, c.x + inset.half, c.y + inset.half);
      scene.add_inset({double(c.x - inset.half), double(c.y - inset.half)},
                      {double(c.x + inset.half), double(c.y + inset.half)}, inset.label);
    }
  }
  scene.set_title(options.title);
  scene.save(out, options.width);
}

}  // namespace footlab::reductions
