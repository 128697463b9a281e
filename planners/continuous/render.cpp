#include "planners/continuous/render.hpp"

#include <cstdio>

#include "planners/scene/render.hpp"

namespace footlab::planners::continuous {

namespace {
std::vector<support::Point2> points(const std::vector<Vec2>& v) {
  std::vector<support::Point2> out;
  for (const Vec2& p : v) out.push_back({p.x, p.y});
  return out;
}
std::string fixed_text(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  return buffer;
}
}  // namespace

void render_plan(const std::filesystem::path& file, const scene::Scene& scene, const robot::Robot& robot,
                 const ContinuousModel& model, const ContinuousResult& r) {
  support::Scene fig;
  scene::draw_scene(fig, scene, robot);
  if (!r.phase_one.path.empty()) {
    // The upper box at the path's states, light, and Φ's centre along the path, thin: the
    // footprints drawn over them stay readable.
    support::Style upper;
    upper.stroke = support::Color{0.4, 0.4, 0.8, 0.35};
    upper.line_width = 0.6;
    upper.dashed = true;
    for (const PhiConfig& c : r.phase_one.path) {
      const Rect box{c.c + rotate({model.upper.centre_x, 0}, c.theta), c.theta, model.upper.length / 2, model.upper.width / 2};
      fig.polygon(points(box.corners()), upper);
    }
    const PathFunction s(model, r.phase_one.path);
    const int n = std::max(20, static_cast<int>(s.length() / 0.01));
    std::vector<support::Point2> centre;
    for (int i = 0; i <= n; ++i) centre.push_back({s.at(double(i) / n).c.x, s.at(double(i) / n).c.y});
    support::Style line;
    line.stroke = support::Color{0.6, 0.3, 0.0, 0.8};
    line.line_width = 0.8;
    fig.polyline(centre, line);
  }
  // The soles as outlines, left and right alternating in two colours, numbered every k-th step
  // (about 15 numbers over the plan).
  const std::size_t count = r.plan.footprints.size();
  const std::size_t every = count <= 20 ? 1 : count <= 80 ? 5 : count <= 200 ? 10 : 25;
  scene::draw_footprints(fig, r.plan.footprints, robot, scene::FootprintDrawing{false, every, 0.9});
  // A magnified window around the middle footprint shows consecutive soles one by one.
  if (count >= 4) {
    const Vec2 m = r.steps.footprints[r.steps.footprints.size() / 2].pose.p;
    constexpr double kHalf = 0.35;
    fig.add_inset({m.x - kHalf, m.y - kHalf}, {m.x + kHalf, m.y + kHalf}, "0.7 m x 0.7 m around footprint " +
                  std::to_string(r.steps.footprints.size() / 2));
  }
  const std::size_t beyond = r.steps.count(StepSource::beyond_phi);
  fig.set_title("continuous planner (" + r.plan.planner + "): " + std::to_string(r.plan.steps.size()) + " steps" +
                (beyond ? " (" + std::to_string(beyond) + " beyond Φ)" : std::string()) + (r.plan.found ? "" : ", not found") +
                "; soles numbered every " + std::to_string(every) + ", Φ's path, its upper box at the path's states");
  fig.save(file, 1000);
}

void render_model(const std::filesystem::path& file, const robot::Robot& robot, const ContinuousModel& m, double delta) {
  support::Scene fig;
  const geometry::PhiParams params = m.phi.params();
  const PhiConfig c{{0, 0}, 0, delta};
  support::Style part;
  part.stroke = support::Color{0.75, 0.5, 0.2, 1};
  part.fill = support::Color{0.95, 0.85, 0.6, 0.5};
  support::Style upper;
  upper.stroke = support::Color{0.3, 0.3, 0.8, 1};
  upper.dashed = true;
  upper.line_width = 1.5;
  const Rect ub{{m.upper.centre_x, 0}, 0, m.upper.length / 2, m.upper.width / 2};
  fig.polygon(points(ub.corners()), upper);
  support::Style lower;
  lower.stroke = support::Color{0.1, 0.5, 0.1, 1};
  lower.line_width = 1.5;
  support::Style sole;
  sole.stroke = support::Color{0.2, 0.2, 0.2, 1};
  sole.fill = support::Color{0.6, 0.6, 0.6, 0.6};
  const double r2 = m.phi.r / 2, h2 = m.phi.h / 2;
  const FootPose feet[2] = {{{0.03, (1 - delta) * (r2 + h2) / 2}, 0}, {{-0.02, -(1 + delta) * (r2 + h2) / 2}, 0}};
  for (const FootPose& f : feet) {
    fig.polygon(points(Rect{f.p + Vec2{m.lower.centre_x, 0}, 0, m.lower.length / 2, m.lower.width / 2}.corners()), lower);
    fig.polygon(points(Rect{f.p + Vec2{robot.foot_box.centre.x(), 0}, 0, robot.legs.foot_length / 2, robot.legs.foot_width / 2}.corners()), sole);
  }
  for (Part p : {Part::left, Part::right}) fig.polygon(points(geometry::part_outline(params, c, p, 64)), part);
  support::Style text;
  fig.label({-ub.half_x, ub.half_y + 0.03}, "from above: upper box (dashed), Φ_L, Φ_R (δ = " + fixed_text(delta) + "), lower boxes, soles", text, 11);
  // Side view, to the right: x along Φ's axis, z up (same scale).
  const double ox = ub.half_x + 0.5;
  support::Style floor;
  floor.stroke = support::Color{0, 0, 0, 1};
  fig.polyline({{ox - 0.45, 0}, {ox + 0.45, 0}}, floor);
  fig.polygon({{ox + ub.centre.x - ub.half_x, m.h_m}, {ox + ub.centre.x + ub.half_x, m.h_m}, {ox + ub.centre.x + ub.half_x, m.upper.top},
               {ox + ub.centre.x - ub.half_x, m.upper.top}},
              upper);
  for (const FootPose& f : feet) {
    const double x0 = ox + f.p.x + m.lower.centre_x - m.lower.length / 2, x1 = x0 + m.lower.length;
    fig.polygon({{x0, 0}, {x1, 0}, {x1, m.h_m}, {x0, m.h_m}}, lower);
  }
  support::Style hm;
  hm.stroke = support::Color{0.8, 0.1, 0.1, 1};
  hm.dashed = true;
  fig.polyline({{ox - 0.45, m.h_m}, {ox + 0.45, m.h_m}}, hm);
  fig.label({ox - 0.45, m.h_m + 0.02}, "h_m = " + fixed_text(m.h_m) + " m", text, 11);
  fig.label({ox - 0.45, m.upper.top + 0.03}, "side view: lower boxes up to h_m, upper box from h_m to " + fixed_text(m.upper.top) + " m", text, 11);
  fig.set_title("the two-level hybrid bounding box (§6.7): lower " + fixed_text(m.lower.length) + " x " + fixed_text(m.lower.width) +
                " m, upper " + fixed_text(m.upper.length) + " x " + fixed_text(m.upper.width) + " m, Φ r = " + fixed_text(m.phi.r) +
                ", h = " + fixed_text(m.phi.h));
  fig.save(file);
}

}  // namespace footlab::planners::continuous
