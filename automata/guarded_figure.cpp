#include "automata/guarded_figure.hpp"

#include "support/figure.hpp"

namespace footlab::automata {

Machine fig_2_6_machine() {
  Machine m;
  for (const char* name : {"p0", "p1", "p2"}) m.add_state(name);
  m.guards = {{"p0", "x=0 & y=0"}, {"p1", "x!=0 & y!=0"}, {"p2", "x=0"}};
  return m;
}

void draw_guard_obstacles(const Machine& m, const Guards& guards, int r, const std::filesystem::path& path) {
  support::Scene scene;
  const double gap = 3;
  const double width = 2 * r + 1;
  support::Style obstacle;
  obstacle.fill = support::Color{0.25, 0.25, 0.3, 1};
  obstacle.stroke = support::Color{0.1, 0.1, 0.1, 1};
  obstacle.line_width = 0.5;
  support::Style free_cell;
  free_cell.fill = support::Color{0.95, 0.95, 0.9, 1};
  free_cell.stroke = support::Color{0.75, 0.75, 0.75, 1};
  free_cell.line_width = 0.5;
  support::Style text;
  std::size_t panel = 0;
  for (StateId q = 0; q < m.state_count(); ++q) {
    const StateGuard& g = guards.of_state[q];
    if (g.kind == StateGuard::Kind::none) continue;
    const double ox = static_cast<double>(panel++) * (width + gap);
    for (int x = -r; x <= r; ++x)
      for (int y = -r; y <= r; ++y) {
        const bool allowed = g.allows(x, y);
        const support::Point2 lo{ox + x + r, static_cast<double>(y + r)};
        scene.box(lo, {lo.x + 1, lo.y + 1}, allowed ? free_cell : obstacle);
      }
    const std::string guard = g.kind == StateGuard::Kind::formula ? g.formula.str() : "finite guard";
    scene.label({ox + width / 2 - r / 2.0, width + 1.2}, m.state_name(q) + ": allowed iff " + guard, text, 13);
  }
  scene.set_title("Guards as obstacles, one panel per posture (cf. Fig. 2.6); dark = forbidden (x, y)");
  scene.save(path, 900);
}

}  // namespace footlab::automata
