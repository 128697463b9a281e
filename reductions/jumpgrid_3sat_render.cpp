#include "reductions/jumpgrid_3sat_render.hpp"

#include <algorithm>

#include "reductions/jumpgrid_3sat.hpp"
#include "support/figure.hpp"

namespace footlab::reductions {

namespace {
using support::Color;
using support::Point2;
using support::Style;

// "lane -15 = (1, 0, 0) mod (2, 3, 5)": the residues that decide its literals.
std::string lane_text(const SieveLayout& layout, std::int64_t lane) {
  std::string residues, moduli;
  for (std::size_t i = 0; i < layout.moduli.size(); ++i) {
    const std::int64_t m = layout.moduli[i];
    if (i) residues += ", ", moduli += ", ";
    residues += std::to_string(residue(lane, m));
    moduli += std::to_string(m);
  }
  std::string text = "lane ";
  text += std::to_string(lane);
  text += " = (";
  text += residues;
  text += ") mod (";
  text += moduli;
  text += ")";
  return text;
}
}  // namespace

void render_sieve_view(const JumpInstance& instance, const Cnf3& formula, const std::vector<LatticePoint>& path,
                       const SieveViewOptions& options, const std::filesystem::path& out) {
  const SieveLayout layout = plan_sieve_layout(formula);
  const std::int64_t L = layout.lane_width;
  const auto decoded = decode_path(instance, formula, path);
  const std::int64_t centre = decoded ? decoded->lane : 0;
  const std::int64_t lane_lo = centre - options.lanes_around, lane_hi = centre + options.lanes_around;
  const std::int64_t u_lo = lane_lo * L - 2, u_hi = (lane_hi + 1) * L + 1;
  std::int64_t t_lo = INT64_MAX, t_hi = INT64_MIN;
  for (const ClauseSieve& s : layout.sieves)
    for (std::int64_t n = lane_lo; n <= lane_hi; ++n)
      t_lo = std::min(t_lo, sieve_time(s, n) - 4), t_hi = std::max(t_hi, sieve_time(s, n) + 4);

  // Time is stretched so the figure is about as wide as tall.
  const double sx = std::max(1.0, 1.3 * double(u_hi - u_lo) / double(t_hi - t_lo + 1));
  auto at = [sx](double t, double u) { return Point2{sx * t, u}; };
  support::Scene scene;
  const ObstacleIndex obstacles(instance);
  const Style free_style{Color{0.72, 0.72, 0.72, 1}, Color{0.72, 0.72, 0.72, 1}, 0.5, 1.2};
  const Style blocked_style{Color{0.75, 0.1, 0.1, 1}, Color{0.75, 0.1, 0.1, 1}, 0.5, 2.2};
  for (std::int64_t t = t_lo; t <= t_hi; ++t)
    for (std::int64_t u = u_lo; u <= u_hi; ++u)
      if ((t - u) % 2 == 0)
        scene.point(at(double(t), double(u)), obstacles.blocked(lattice_point(instance, {t, u})) ? blocked_style : free_style);
  Style boundary{Color{0.3, 0.3, 0.6, 1}, std::nullopt, 0.8};
  boundary.dashed = true;
  Style text{Color{0.15, 0.15, 0.15, 1}, std::nullopt};
  for (std::int64_t n = lane_lo; n <= lane_hi + 1; ++n)
    scene.polyline({at(double(t_lo) - 0.5, double(n * L) - 0.5), at(double(t_hi) + 0.5, double(n * L) - 0.5)}, boundary);
  for (std::int64_t n = lane_lo; n <= lane_hi; ++n)
    scene.label({sx * double(t_lo) - 16 * 1.3, double(n * L + L / 2)},
                lane_text(layout, n), text, 10);
  for (const ClauseSieve& s : layout.sieves) {
    std::string name = "C";  // (not "C" + ...: GCC 12 warns falsely on it, -Wrestrict)
    name += std::to_string(s.clause + 1);
    scene.label(at(double(sieve_time(s, centre)) - 0.4, double(u_hi) + 2.0), name, text, 11);
  }
  std::vector<Point2> walk;
  for (const LatticePoint& p : path)
    if (const auto tu = time_position(instance, p); tu && tu->t >= t_lo && tu->t <= t_hi && tu->u >= u_lo && tu->u <= u_hi)
      walk.push_back(at(double(tu->t), double(tu->u)));
  if (!walk.empty()) {
    scene.polyline(walk, Style{Color{0.05, 0.45, 0.15, 1}, std::nullopt, 2.0});
    for (const Point2& p : walk) scene.point(p, Style{Color{0.05, 0.45, 0.15, 1}, Color{0.05, 0.45, 0.15, 1}, 0.5, 2.6});
  }
  scene.set_view({sx * double(t_lo) - 17 * 1.3, double(u_lo) - 2}, {sx * double(t_hi) + 1, double(u_hi) + 4});
  scene.set_title(options.title);
  scene.save(out, options.width);
}

}  // namespace footlab::reductions
