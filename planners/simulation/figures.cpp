#include "planners/simulation/figures.hpp"

#include <cmath>

#include "planners/simulation/verdict.hpp"
#include "support/figure.hpp"

namespace footlab::planners::simulation {

void plot_simulation(const SimulationTrace& trace, const robot::Robot& robot, const std::filesystem::path& path) {
  support::LinePlot zmp;
  zmp.title = "Planned ZMP and the ZMP of the simulated contact forces";
  zmp.x_label = "t (s)";
  zmp.y_label = "m";
  zmp.width = 1000;
  std::vector<double> t, px, py, sx, sy, st, wt, wz;
  for (const SimulatedSample& s : trace.samples) {
    wt.push_back(s.t), wz.push_back(s.waist.p.z());
    if (s.planned_zmp) t.push_back(s.t), px.push_back(s.planned_zmp->x()), py.push_back(s.planned_zmp->y());
    if (s.zmp) st.push_back(s.t), sx.push_back(s.zmp->x()), sy.push_back(s.zmp->y());
  }
  using Style = support::Series::Style;
  zmp.add("simulated x", st, sx, Style::line).color = support::Color{0.55, 0.7, 0.95, 1};
  zmp.add("simulated y", st, sy, Style::line).color = support::Color{0.95, 0.65, 0.55, 1};
  zmp.add("planned x", t, px, Style::line).color = support::Color{0.1, 0.25, 0.7, 1};
  zmp.add("planned y", t, py, Style::line).color = support::Color{0.7, 0.15, 0.1, 1};
  zmp.save(path);

  support::LinePlot waist;
  waist.title = "Simulated waist height (planned: the gait's waist height)";
  waist.x_label = "t (s)";
  waist.y_label = "z (m)";
  waist.width = 1000;
  waist.add("simulated", wt, wz, Style::line);
  waist.add("planned", {wt.front(), wt.back()}, {robot.gait.waist_height, robot.gait.waist_height}, Style::line).dashed = true;
  waist.save(path.parent_path() / (path.stem().string() + "_waist" + path.extension().string()));

  support::LinePlot tilt;
  tilt.title = "Simulated waist tilt (the angle of its z axis to the vertical; fell beyond 20 deg)";
  tilt.x_label = "t (s)";
  tilt.y_label = "tilt (deg)";
  tilt.width = 1000;
  std::vector<double> deg;
  for (const SimulatedSample& s : trace.samples) deg.push_back(waist_tilt(s.waist) * 180 / M_PI);
  tilt.add("simulated", wt, deg, Style::line);
  tilt.save(path.parent_path() / (path.stem().string() + "_tilt" + path.extension().string()));
}

void plot_zmp_with_and_without_stabilizer(const SimulationTrace& stabilized, const SimulationTrace& open_loop,
                                          const std::filesystem::path& path,
                                          const std::optional<std::array<double, 2>>& window) {
  using Style = support::Series::Style;
  auto in_window = [&](double t) { return !window || (t >= (*window)[0] && t <= (*window)[1]); };
  for (int axis : {1, 0}) {
    support::LinePlot plot;
    plot.title = std::string("ZMP ") + (axis ? "y" : "x") + ": planned, simulated open loop and with the stabilizer";
    plot.x_label = "t (s)";
    plot.y_label = std::string(axis ? "y" : "x") + " (m)";
    plot.width = 1000;
    plot.x_range = window;
    std::vector<double> t, planned;
    for (const SimulatedSample& s : stabilized.samples)
      if (s.planned_zmp && in_window(s.t)) t.push_back(s.t), planned.push_back((*s.planned_zmp)[axis]);
    auto simulated = [&](const SimulationTrace& trace, const char* name, support::Color color) {
      std::vector<double> ts, v;
      for (const SimulatedSample& s : trace.samples)
        if (s.zmp && in_window(s.t)) ts.push_back(s.t), v.push_back((*s.zmp)[axis]);
      plot.add(name, ts, v, Style::line).color = color;
    };
    simulated(open_loop, "simulated, open loop", support::Color{0.95, 0.6, 0.45, 1});
    simulated(stabilized, "simulated, stabilized", support::Color{0.2, 0.45, 0.85, 1});
    plot.add("planned", t, planned, Style::line).color = support::Color{0, 0, 0, 1};
    plot.save(axis ? path : path.parent_path() / (path.stem().string() + "_x" + path.extension().string()));
  }
}

}  // namespace footlab::planners::simulation
