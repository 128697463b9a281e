#include "geometry/draw_phi.hpp"

#include <cmath>

#include "geometry/draw.hpp"

namespace footlab::geometry {

namespace {
support::Point2 p2(Vec2 v) { return {v.x, v.y}; }
const support::Color kLeft{0.15, 0.35, 0.85, 1}, kRight{0.85, 0.2, 0.15, 1};
}  // namespace

void draw_phi(support::Scene& scene, const PhiParams& params, const PhiConfig& config, double opacity) {
  for (Part part : {Part::left, Part::right}) {
    std::vector<support::Point2> outline;
    for (Vec2 v : part_outline(params, config, part)) outline.push_back(p2(v));
    support::Color c = part == Part::left ? kLeft : kRight;
    support::Color fill = c;
    fill.a = 0.12 * opacity;
    c.a = opacity;
    scene.polygon(outline, {c, fill, 1.0});
  }
  scene.point(p2(config.c), {support::Color{0, 0, 0, opacity}, support::Color{0, 0, 0, opacity}, 1, 1.5});
}

void draw_stances(support::Scene& scene, const PhiParams& params, const std::vector<Stance>& stances) {
  const double radius = to_double(params.foot_diameter) / 2;
  auto foot = [&](const FootPose& f, support::Color c) {
    support::Color fill = c;
    fill.a = 0.25;
    scene.circle(p2(f.p), radius, {c, fill, 1.2});
    Vec2 tip = f.p + radius * Vec2{std::cos(f.theta), std::sin(f.theta)};
    scene.polyline({p2(f.p), p2(tip)}, {c, std::nullopt, 1.2});
  };
  for (size_t k = 0; k < stances.size(); ++k) {
    if (k == 0 || stances[k].left.p.x != stances[k - 1].left.p.x || stances[k].left.p.y != stances[k - 1].left.p.y)
      foot(stances[k].left, kLeft);
    if (k == 0 || stances[k].right.p.x != stances[k - 1].right.p.x || stances[k].right.p.y != stances[k - 1].right.p.y)
      foot(stances[k].right, kRight);
  }
}

void save_phi_shape_figure(const PhiParams& params, const std::vector<double>& deltas,
                           const std::filesystem::path& file) {
  support::Scene scene;
  scene.set_title("Φ (r = " + to_string(params.r) + ", h = " + to_string(params.h) +
                  "): Φ_L blue, Φ_R red, for δ = 0 and homotheties δ ≠ 0 (Fig. 6.11)");
  const double r = params.r_d();
  for (size_t i = 0; i < deltas.size(); ++i) {
    PhiConfig c{{i * 1.4 * r, 0}, 0, deltas[i]};
    draw_phi(scene, params, c, 1.0);
    // The stripe of width (1-δ)h/2 + (1+δ)h/2 = h and the direction θ.
    scene.polyline({p2(c.c), p2(c.c + Vec2{0.3 * r, 0})}, {support::Color{0, 0, 0, 1}, std::nullopt, 1.0});
    char text[64];
    std::snprintf(text, sizeof text, "δ = %.2f", deltas[i]);
    scene.label(p2(c.c + Vec2{-0.2 * r, -0.62 * r}), text, {}, 12);
  }
  scene.save(file);
}

void save_phi_plan_figure(const Environment& env, const PhiParams& params, const std::vector<PhiConfig>& configs,
                          std::size_t stride, const std::vector<Stance>& stances, const std::filesystem::path& file,
                          const std::string& title) {
  support::Scene scene;
  scene.set_title(title);
  draw_obstacles(scene, env, nullptr);
  std::vector<support::Point2> centres;
  for (const auto& c : configs) centres.push_back(p2(c.c));
  if (!centres.empty()) scene.polyline(centres, {support::Color{0.2, 0.2, 0.2, 1}, std::nullopt, 1.0, 3, true});
  for (size_t k = 0; k < configs.size(); k += std::max<std::size_t>(1, stride)) draw_phi(scene, params, configs[k], 0.45);
  if (!configs.empty()) draw_phi(scene, params, configs.back(), 0.45);
  draw_stances(scene, params, stances);
  scene.save(file);
}

}  // namespace footlab::geometry
