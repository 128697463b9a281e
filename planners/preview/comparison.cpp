#include "planners/preview/comparison.hpp"

#include <cmath>

#include "planners/preview/generator.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/figure.hpp"

namespace footlab::planners::preview {

void plot_generators(const robot::Robot& robot, const wpg::StepsFile& steps, int axis, const std::filesystem::path& path) {
  const PreviewGenerator generator(robot);
  const PreviewWalk walk = generator.generate(plan_from_steps(robot, steps.first_support, steps.steps), false);
  wpg::Sequence seq = wpg::make_walk(robot, steps.first_support, steps.steps);
  const robot::SelfCollision collision(robot);
  wpg::smooth(robot, seq, wpg::kinematic_check(robot, collision));
  const std::vector<wpg::Sample> half = wpg::sample(robot, seq, robot.gait.sample_dt);
  support::LinePlot plot;
  plot.title = std::string("CoM and ZMP (") + (axis == 0 ? "x" : "y") + ") of the same steps: preview control vs half-steps";
  plot.x_label = "t (s)";
  plot.y_label = axis == 0 ? "x (m)" : "y (m)";
  plot.width = 960;
  auto series = [&](const std::vector<wpg::Sample>& s, auto value) {
    std::vector<double> t, v;
    for (const wpg::Sample& x : s) t.push_back(x.t), v.push_back(value(x));
    return std::pair{t, v};
  };
  using S = support::Series::Style;
  auto [t1, ref] = series(walk.samples, [&](const wpg::Sample& s) {
    return walk.zmp_reference[static_cast<std::size_t>(std::lround(s.t / generator.parameters().dt))][axis];
  });
  plot.add("preview: ZMP reference", t1, ref, S::line).dashed = true;
  auto [t2, p] = series(walk.samples, [&](const wpg::Sample& s) { return s.state.zmp[axis]; });
  plot.add("preview: cart-table ZMP", t2, p, S::line);
  auto [t3, c] = series(walk.samples, [&](const wpg::Sample& s) { return s.state.com[axis]; });
  plot.add("preview: CoM", t3, c, S::line);
  auto [t4, hp] = series(half, [&](const wpg::Sample& s) { return s.state.zmp[axis]; });
  plot.add("half-steps (smoothed): ZMP", t4, hp, S::line);
  auto [t5, hc] = series(half, [&](const wpg::Sample& s) { return s.state.com[axis]; });
  plot.add("half-steps (smoothed): CoM", t5, hc, S::line);
  plot.save(path);
}

}  // namespace footlab::planners::preview
