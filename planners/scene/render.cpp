#include "planners/scene/render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace footlab::planners::scene {

namespace {

support::Point2 p2(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

template <class Points>
std::vector<support::Point2> outline(const Points& points) {
  std::vector<support::Point2> out;
  for (const auto& p : points) out.push_back(p2(p));
  return out;
}

support::Style ink(support::Color c) {
  support::Style s;
  s.stroke = c;
  return s;
}

const support::Color kLeft{0.10, 0.35, 0.85, 1}, kRight{0.85, 0.20, 0.15, 1};

}  // namespace

support::Color box_fill(const Box& box, double tallest) {
  const double shade = 0.85 - 0.55 * (tallest > 0 ? box.top() / tallest : 0);  // higher: darker
  return {0.95, shade, shade * 0.6, box.bottom() > 0 ? 0.55 : 0.9};
}

void draw_scene(support::Scene& figure, const Scene& scene, const robot::Robot& robot) {
  const Bounds& b = scene.bounds;
  figure.box({b.xmin, b.ymin}, {b.xmax, b.ymax}, {support::Color{0.3, 0.3, 0.3, 1}, support::Color{0.97, 0.96, 0.93, 1}, 1.5});
  for (const Hole& h : scene.holes)
    figure.polygon(outline(h.vertices), {support::Color{0.1, 0.1, 0.1, 1}, support::Color{0.25, 0.25, 0.25, 1}, 1.0});
  double top = 0;
  for (const Box& box : scene.boxes) top = std::max(top, box.top());
  for (const Box& box : scene.boxes) {
    const bool raised = box.bottom() > 0;
    support::Style style{support::Color{0.45, 0.25, 0.05, 1}, box_fill(box, top), 1.2};
    style.dashed = raised;
    figure.polygon(outline(box.outline()), style);
    char text[64];
    if (raised)
      std::snprintf(text, sizeof text, "%.0f-%.0f cm", box.bottom() * 100, box.top() * 100);
    else
      std::snprintf(text, sizeof text, "%.0f cm", box.top() * 100);
    figure.label(p2(box.centre.head<2>()), text, ink({0.3, 0.15, 0.0, 1}), 10);
  }
  figure.circle({scene.goal.x, scene.goal.y}, scene.goal.radius,
                {support::Color{0.1, 0.6, 0.2, 1}, support::Color{0.4, 0.85, 0.4, 0.35}, 1.5});
  figure.label({scene.goal.x, scene.goal.y + scene.goal.radius + 0.05}, "goal", ink({0.1, 0.5, 0.1, 1}), 11);
  draw_footprints(figure, {scene.start}, robot, false);
  const Eigen::Vector2d s{scene.start.x, scene.start.y};
  figure.label({s.x(), s.y() - robot.legs.foot_length * 0.8}, "start", ink({0, 0, 0, 1}), 11);
}

void draw_footprints(support::Scene& figure, const std::vector<Footprint>& footprints, const robot::Robot& robot,
                     bool numbered) {
  draw_footprints(figure, footprints, robot, FootprintDrawing{true, numbered ? 1u : 0u, 1.0});
}

void draw_footprints(support::Scene& figure, const std::vector<Footprint>& footprints, const robot::Robot& robot,
                     const FootprintDrawing& d) {
  for (std::size_t k = 0; k < footprints.size(); ++k) {
    const Footprint& f = footprints[k];
    const support::Color c = f.foot == Side::left ? kLeft : kRight;
    support::Style sole{c, std::nullopt, d.line_width};
    if (d.filled) sole.fill = support::Color{c.r, c.g, c.b, 0.18};
    figure.polygon(outline(sole_outline(robot, f)), sole);
    if (d.label_every > 0 && (k % d.label_every == 0 || k + 1 == footprints.size()))
      figure.label({f.x, f.y}, std::to_string(k), ink(c), 8);
  }
}

void render_scene(const std::filesystem::path& path, const Scene& scene, const robot::Robot& robot, const Plan* plan,
                  const std::string& title) {
  support::Scene figure;
  std::string t = title.empty() ? (scene.name.empty() ? std::string("scene") : scene.name) : title;
  if (plan) {
    char text[160];
    if (plan->found)
      std::snprintf(text, sizeof text, " - %s: %zu steps, %.3f s", plan->planner.c_str(), plan->steps.size(), plan->time_s);
    else
      std::snprintf(text, sizeof text, " - %s: not found in %.3f s", plan->planner.c_str(), plan->time_s);
    t += text;
  }
  figure.set_title(t);
  draw_scene(figure, scene, robot);
  if (plan) draw_footprints(figure, plan->footprints, robot, true);
  figure.set_view({scene.bounds.xmin, scene.bounds.ymin}, {scene.bounds.xmax, scene.bounds.ymax});
  figure.save(path, 900);
}

}  // namespace footlab::planners::scene
