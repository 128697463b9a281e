#include "automata/hrp2_figure.hpp"

#include <cmath>
#include <map>
#include <numbers>

#include "automata/lattice_astar.hpp"
#include "support/figure.hpp"
#include "support/text.hpp"

namespace footlab::automata {

ReachableFigure draw_reachable_set(const SteppingCapabilities& caps, const SteppingMachine& sm, int steps,
                                   const std::filesystem::path& path) {
  const double rho = sm.resolution;
  const std::vector<LatticeLayer> layers = lattice_layers(sm.machine, Configuration{0, 0, 0}, steps, 20'000'000);
  ReachableFigure out;
  out.configurations.assign(steps + 1, 0);
  out.cells.assign(steps + 1, 0);
  std::map<std::pair<std::int64_t, std::int64_t>, int> cell_steps;  // least steps per grid point
  for (const LatticeLayer& l : layers) {
    ++out.configurations[l.steps];
    auto [it, fresh] = cell_steps.try_emplace({l.x, l.y}, l.steps);
    if (!fresh) it->second = std::min(it->second, l.steps);
  }
  for (const auto& [cell, k] : cell_steps) ++out.cells[k];
  support::Scene scene;
  for (int k = steps; k >= 0; --k)
    for (const auto& [cell, least] : cell_steps) {
      if (least != k) continue;
      const support::Point2 lo{(cell.first - 0.5) * rho, (cell.second - 0.5) * rho};
      const support::Point2 hi{(cell.first + 0.5) * rho, (cell.second + 0.5) * rho};
      support::Color c = support::palette(static_cast<std::size_t>(k));
      c.a = 0.55;
      scene.box(lo, hi, support::Style{std::nullopt, c, 0, 0, false});
    }
  // The robot's own steps from the initial posture at the origin, facing x: one and two steps.
  struct Pose {
    std::size_t posture;
    double x, y, phi;
  };
  std::vector<Pose> frontier{{caps.initial_posture, 0, 0, std::numbers::pi * caps.initial_theta.get_d()}};
  for (int k = 1; k <= std::min(steps, 2); ++k) {
    std::vector<Pose> next;
    for (const Pose& p : frontier)
      for (const TwoStepSequence& s : caps.sequences) {
        if (s.from != p.posture) continue;
        const double c = std::cos(p.phi), si = std::sin(p.phi);
        next.push_back({s.to, p.x + c * s.x - si * s.y, p.y + si * s.x + c * s.y, p.phi + std::numbers::pi * s.theta.get_d()});
      }
    const support::Style dot{std::nullopt, support::Color{0, 0, 0, k == 1 ? 0.9 : 0.25}, 0, k == 1 ? 1.6 : 0.6, false};
    for (const Pose& p : next) scene.point({p.x, p.y}, dot);
    frontier = std::move(next);
  }
  scene.point({0, 0}, support::Style{support::Color{0, 0, 0, 1}, support::Color{1, 1, 1, 1}, 1.5, 5, false});
  static const char* names[] = {"blue", "red", "green", "orange", "purple", "brown", "pink", "grey"};
  std::string title = "From L@0, rho = " + support::format_measured(100 * rho) + " cm: least steps";
  for (int k = 1; k <= steps; ++k) title += std::string(k > 1 ? ", " : " ") + names[k % 8] + " " + std::to_string(k);
  title += "; dots: real steps (1, 2)";
  // A 1 m scale bar below the figure's lowest cell.
  double ymin = 0, xmin = 0;
  for (const auto& [cell, k] : cell_steps) ymin = std::min(ymin, cell.second * rho), xmin = std::min(xmin, cell.first * rho);
  const support::Style bar{support::Color{0, 0, 0, 1}, std::nullopt, 2, 0, false};
  scene.polyline({{xmin, ymin - 0.1}, {xmin + 1, ymin - 0.1}}, bar);
  scene.label({xmin + 0.45, ymin - 0.16}, "1 m", bar, 13);
  scene.set_title(title);
  scene.save(path, 1000);
  return out;
}

}  // namespace footlab::automata
