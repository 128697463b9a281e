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
// For instances of `reduce 3sat-jumpgrid` (lane layout): names of the gadgets, clause rows and
// assignment groups, so that a large instance reads as a schematic.
void label_lane_layout(support::Scene& scene, const JumpInstance& instance) {
  const support::Json& c = instance.construction;
  if (!c.is_object() || c.value("layout", std::string()) != "lanes") return;
  const auto clauses = c.value("clauses", std::int64_t{0}), variables = c.value("variables", std::int64_t{0});
  const auto pitch = c.value("lane_pitch", std::int64_t{8}), top = c.value("lane_top", std::int64_t{0});
  Style text;
  text.stroke = Color{0.15, 0.15, 0.15, 1};
  const double left = double(instance.start.x) - 2.8;
  if (clauses <= 40)
    for (std::int64_t i = 0; i < clauses; ++i)
      scene.label({left, double(top - 4 * i) - 0.3}, std::string("C") + std::to_string(i + 1), text, 10);
  const std::int64_t lanes = std::int64_t{1} << variables;
  if (lanes <= 32)
    for (std::int64_t g = 0; g < lanes; ++g)
      scene.label({double(pitch * g) + 0.3, double(top) + 1.6}, std::string("g") + std::to_string(g), text, 10);
  scene.label({double(instance.start.x) + 3, double(instance.start.y) + 0.6}, "splitter: free row", text, 11);
  scene.label({double(instance.goal.x) - 12, double(instance.goal.y) - 1.6}, "merger: free row", text, 11);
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
    for (const auto& p : line) scene.point(p, landing);
  }
  Style start_style{Color{0.1, 0.3, 0.9, 1}, Color{0.1, 0.3, 0.9, 1}, 1, 4.5};
  Style goal_style{Color{0.9, 0.5, 0.0, 1}, Color{0.9, 0.5, 0.0, 1}, 1, 4.5};
  scene.point(to_point(instance.start), start_style);
  scene.point(to_point(instance.goal), goal_style);
  scene.label({double(instance.start.x) + 0.6, double(instance.start.y) + 0.6}, "S", Style{}, 13);
  scene.label({double(instance.goal.x) + 0.6, double(instance.goal.y) + 0.6}, "G", Style{}, 13);
  label_lane_layout(scene, instance);
  scene.set_view({double(box.xlo) - 3, double(box.ylo) - 3}, {double(box.xhi) + 3, double(box.yhi) + 3});
  if (!lattice) {
    // Zoomed windows at lattice resolution around S and G.
    constexpr std::int64_t half = 10;
    for (const LatticePoint& c : {instance.start, instance.goal}) {
      draw_lattice(scene, instance, c.x - half, c.y - half, c.x + half, c.y + half);
      scene.add_inset({double(c.x - half), double(c.y - half)}, {double(c.x + half), double(c.y + half)},
                      c == instance.start ? "near S" : "near G");
    }
  }
  scene.set_title(options.title);
  scene.save(out, options.width);
}

}  // namespace footlab::reductions
