#include "planners/wpg/transition_model.hpp"

#include <numbers>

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
                                      const Placement& step) {
  const Sequence seq = make_walk(robot, Side::left, {step});
  // Stops at the first violation: only the verdict matters here (the minima are up to that sample).
  const KinematicSummary k = kinematic_summary(robot, collision, sample(robot, seq, robot.gait.sample_dt), true);
  TransitionVerdict v;
  v.step = step;
  v.reachable = k.reachable;
  v.min_self_distance = k.min_self_distance;
  v.min_joint_margin = k.min_joint_margin;
  v.min_zmp_margin = min_zmp_support_margin(robot, seq).min_margin;
  v.kept = k.feasible() && v.min_zmp_margin >= robot.gait.zmp_margin;
  return v;
}

std::vector<TransitionVerdict> evaluate_grid(const robot::Robot& robot, const TransitionGrid& grid, int jobs,
                                             bool progress) {
  const robot::SelfCollision collision(robot);
  std::vector<TransitionVerdict> out(grid.size());
  support::Progress bar("transition grid", grid.size(), progress);
  support::parallel_for(grid.size(), jobs, [&](std::size_t i) {
    out[i] = evaluate_transition(robot, collision, grid.point(i));
    bar.advance();
  });
  bar.finish();
  return out;
}

support::Json model_json(const robot::Robot& robot, const TransitionGrid& grid,
                         const std::vector<TransitionVerdict>& verdicts) {
  support::Json left = support::Json::array(), right = support::Json::array();
  std::size_t kept = 0;
  for (const TransitionVerdict& v : verdicts) {
    if (!v.kept) continue;
    ++kept;
    left.push_back({v.step.x, v.step.y, v.step.yaw / kDeg});
    right.push_back({v.step.x, -v.step.y, -v.step.yaw / kDeg});  // symmetry of §5.1.1
  }
  return {{"left", left},
          {"right", right},
          {"counts", {{"kept", kept}, {"grid", grid.size()}}},
          {"criterion", "reachable, no joint-limit violation, no self-collision along the sampled trajectory"},
          {"grid", grid.to_json()},
          {"robot", robot.to_json()}};
}

}  // namespace footlab::planners::wpg
