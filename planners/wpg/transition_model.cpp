#include "planners/wpg/transition_model.hpp"

#include <cstdio>
#include <numbers>

#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::planners::wpg {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

Placement TransitionGrid::point(std::size_t index) const {
  const int ix = static_cast<int>(index % x.count);
  const int iy = static_cast<int>((index / x.count) % y.count);
  const int it = static_cast<int>(index / (static_cast<std::size_t>(x.count) * y.count));
  return {x.value(ix), y.value(iy), theta_deg.value(it) * kDeg};
}

support::Json TransitionGrid::to_json() const {
  auto axis = [](const GridAxis& a) { return support::Json{{"min", a.lo}, {"max", a.hi}, {"count", a.count}}; };
  return {{"x_m", axis(x)}, {"y_m", axis(y)}, {"theta_deg", axis(theta_deg)}, {"points", size()}};
}

TransitionVerdict evaluate_transition(const robot::Robot& robot, const robot::SelfCollision& collision,
                                      const Placement& step, double down_height, double up_height) {
  const double down = down_height > 0 ? down_height : robot.gait.via_z, up = up_height > 0 ? up_height : robot.gait.via_z;
  const Sequence seq = make_walk(robot, Side::left, {step}, BoundarySolve::at_rest, {down, up});
  // Stops at the first violation: only the verdict matters here (the minima are up to that sample).
  const KinematicSummary k = kinematic_summary(robot, collision, sample(robot, seq, robot.gait.sample_dt), true);
  TransitionVerdict v;
  v.step = step;
  v.down_height = down, v.up_height = up;
  v.reachable = k.reachable;
  v.min_self_distance = k.min_self_distance;
  v.min_joint_margin = k.min_joint_margin;
  v.min_zmp_margin = min_zmp_support_margin(robot, seq).min_margin;
  v.kept = k.feasible() && v.min_zmp_margin >= robot.gait.zmp_margin;
  return v;
}

Feasibility transition_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                   const TransitionVerdict& t, const Margins& margins, bool filtered) {
  const Sequence seq = make_walk(robot, Side::left, {t.step}, BoundarySolve::at_rest, {t.down_height, t.up_height});
  std::vector<Sample> samples = sample(robot, seq, robot.gait.sample_dt);
  if (filtered) {
    DynamicFilterOptions options;
    options.margins = margins;
    filter_waist(robot, collision, samples, options);
  }
  return evaluate_feasibility(robot, collision, samples, margins);
}

std::vector<TransitionVerdict> evaluate_grid(const robot::Robot& robot, const TransitionGrid& grid, int jobs,
                                             bool progress, bool all_heights) {
  const robot::SelfCollision collision(robot);
  const std::vector<double> heights = all_heights ? robot.gait.swing_heights : std::vector<double>{robot.gait.via_z};
  const std::size_t H = heights.size(), pairs = H * H;
  std::vector<TransitionVerdict> out(grid.size() * pairs);
  support::Progress bar("transition grid", out.size(), progress);
  support::parallel_for(out.size(), jobs, [&](std::size_t i) {
    const std::size_t pair = i % pairs;
    out[i] = evaluate_transition(robot, collision, grid.point(i / pairs), heights[pair / H], heights[pair % H]);
    bar.advance();
  });
  bar.finish();
  return out;
}

support::Json model_json(const robot::Robot& robot, const TransitionGrid& grid,
                         const std::vector<TransitionVerdict>& verdicts) {
  support::Json left = support::Json::array(), right = support::Json::array();
  support::Json swing_left = support::Json::array(), swing_right = support::Json::array();
  support::Json per_pair = support::Json::object();
  std::size_t kept = 0;
  bool several_heights = false;
  for (const TransitionVerdict& v : verdicts) {
    several_heights = several_heights || v.down_height != robot.gait.via_z || v.up_height != robot.gait.via_z;
    if (!v.kept) continue;
    char pair[64];
    std::snprintf(pair, sizeof pair, "%g->%g", v.down_height, v.up_height);
    per_pair[pair] = per_pair.value(pair, 0) + 1;
    swing_left.push_back({v.step.x, v.step.y, v.step.yaw / kDeg, v.down_height, v.up_height});
    swing_right.push_back({v.step.x, -v.step.y, -v.step.yaw / kDeg, v.down_height, v.up_height});
    if (v.down_height != robot.gait.via_z || v.up_height != robot.gait.via_z) continue;
    ++kept;
    left.push_back({v.step.x, v.step.y, v.step.yaw / kDeg});
    right.push_back({v.step.x, -v.step.y, -v.step.yaw / kDeg});  // symmetry of §5.1.1
  }
  support::Json model = {
      {"left", left},
      {"right", right},
      {"counts", {{"kept", kept}, {"grid", grid.size()}}},
      {"criterion",
       "reachable, no joint-limit violation, no self-collision along the sampled trajectory, ZMP at least "
       "zmp_margin inside the support polygon"},
      {"grid", grid.to_json()},
      {"robot", robot.to_json()}};
  if (several_heights)
    model["swings"] = {{"heights", robot.gait.swing_heights}, {"left", swing_left}, {"right", swing_right},
                       {"kept", per_pair}};
  return model;
}

}  // namespace footlab::planners::wpg
