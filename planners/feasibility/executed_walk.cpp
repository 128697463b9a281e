#include "planners/feasibility/executed_walk.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "support/error.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::feasibility {

wpg::StepsFile executed_steps(const SteerResult& result) {
  wpg::StepsFile steps;
  steps.first_support = robot::Side::right;  // the left foot swings first (Fig. 3.5)
  for (const ExecutedStep& e : result.steps) steps.steps.push_back(e.request);
  return steps;
}

preview::PreviewWalk executed_walk(const robot::Robot& robot, const preview::PreviewGenerator& generator,
                                   const SteerResult& result) {
  ensure(!result.steps.empty(), "executed_walk: no step");
  const wpg::StepsFile steps = executed_steps(result);
  return generator.generate(preview::plan_from_steps(robot, steps.first_support, steps.steps));
}

namespace {

Placement planar(const Eigen::Vector4d& foot) { return {foot.x(), foot.y(), foot.w()}; }
bool on_ground(const Eigen::Vector4d& foot) { return foot.z() == 0; }
bool same_place(const Placement& a, const Placement& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

// The thesis's frame is that of a left swing foot (Fig. 3.5); a right one is mirrored.
Placement in_thesis_frame(const Placement& p, bool left_swing) {
  return left_swing ? p : Placement{p.x, -p.y, -p.yaw};
}

}  // namespace

std::vector<WalkedStep> steps_as_walked(const std::vector<wpg::Sample>& samples) {
  std::vector<WalkedStep> steps;
  if (samples.empty()) return steps;
  std::array<Placement, 2> print{};  // each foot's current footprint
  for (int f = 0; f < 2; ++f) {
    ensure(on_ground(samples.front().state.foot[f]), "steps_as_walked: a foot starts in the air");
    print[f] = planar(samples.front().state.foot[f]);
  }
  constexpr int kNone = -1;
  int swinging = kNone;  // the foot in the air
  double lift_off = 0;
  for (const wpg::Sample& s : samples) {
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector4d& foot = s.state.foot[f];
      if (swinging != f) {
        if (on_ground(foot)) {
          ensure(same_place(planar(foot), print[f]), "steps_as_walked: a foot slides on the ground");
          continue;
        }
        ensure(swinging == kNone, "steps_as_walked: both feet in the air");
        swinging = f, lift_off = s.t;
      } else if (on_ground(foot)) {
        // Landed: the step from the old footprint to the new one, in the stance foot's frame.
        const int stance = 1 - f;
        const bool left_swing = f == static_cast<int>(robot::Side::left);
        WalkedStep w;
        w.t = lift_off;
        w.left_swing = left_swing;
        w.step = {in_thesis_frame(wpg::relative(print[stance], print[f]), left_swing),
                  in_thesis_frame(wpg::relative(print[stance], planar(foot)), left_swing)};
        steps.push_back(w);
        print[f] = planar(foot);
        swinging = kNone;
      }
    }
  }
  ensure(swinging == kNone, "steps_as_walked: the walk ends with a foot in the air");
  return steps;
}

WalkCheck check_walk(const StepEvaluator& evaluator, const std::vector<wpg::Sample>& samples, int jobs) {
  WalkCheck c;
  c.steps = steps_as_walked(samples);
  support::parallel_for(c.steps.size(), jobs, [&](std::size_t k) { c.steps[k].truth = evaluator.evaluate(c.steps[k].step); });
  c.min_f_sigma = std::numeric_limits<double>::infinity();
  for (const WalkedStep& w : c.steps) {
    c.infeasible += !(w.truth.f_sigma > 0);
    c.min_f_sigma = std::min(c.min_f_sigma, w.truth.f_sigma);
  }
  return c;
}

support::Json WalkCheck::to_json() const {
  return {{"steps_walked", steps.size()},
          {"infeasible_by_f_sigma", infeasible},
          {"min_f_sigma", std::isfinite(min_f_sigma) ? support::Json(min_f_sigma) : support::Json(nullptr)}};
}

double largest_difference(const std::vector<WalkedStep>& walked, const std::vector<ExecutedStep>& executed) {
  if (walked.size() != executed.size()) return std::numeric_limits<double>::infinity();
  double d = 0;
  for (std::size_t k = 0; k < walked.size(); ++k) {
    const StepGeometry &a = walked[k].step, &b = executed[k].step;
    for (const auto& [p, q] : {std::pair{a.from, b.from}, std::pair{a.to, b.to}})
      d = std::max({d, std::abs(p.x - q.x), std::abs(p.y - q.y), std::abs(p.yaw - q.yaw)});
    if (walked[k].left_swing != executed[k].left_swing) return std::numeric_limits<double>::infinity();
  }
  return d;
}

}  // namespace footlab::planners::feasibility
