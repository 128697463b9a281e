#include "experiments/discrete_motion.hpp"

#include <algorithm>
#include <cstdio>
#include <optional>

#include "planners/discrete/plan_motion.hpp"
#include "planners/preview/trajectory_io.hpp"
#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/motion_report.hpp"
#include "support/error.hpp"
#include "support/text.hpp"

namespace footlab::experiments {

namespace {

using namespace planners;

// The plan's motion by the execution generator, checked body by body against the scene's boxes
// (grown by the planners' margin: discrete::clearance_scene) and holes and for IK, joint limits
// and self-collision.
DiscreteMotion preview_motion(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan) {
  const wpg::StepsFile steps = discrete::steps_file(robot, plan);
  const preview::ExecutionGenerator generator(robot);
  preview::Execution walk = generator.generate(steps);
  const robot::SelfCollision self(robot);
  const scene::Scene clear = discrete::clearance_scene(scene);  // the bodies the planners' margin away
  const scene::RobotBoxCollision boxes(robot, clear);
  const std::optional<double> clash = discrete::first_collision(robot, clear, boxes, walk.samples, &self);
  const wpg::MotionReport checks = wpg::check_motion(robot, self, walk.samples, steps.first_support, steps.steps);
  char text[480];
  DiscreteMotion out;
  if (clash) {
    // Whether the plan's own motion, the half-steps the planner's transitions stand for, is clear.
    const wpg::Sequence raw = discrete::plan_walk(robot, plan);
    const std::optional<double> raw_clash =
        discrete::first_collision(robot, clear, boxes, wpg::sample(robot, raw, robot.gait.sample_dt), &self);
    std::string half_steps = "clear";
    if (raw_clash) {
      std::size_t h = 0;
      while (h + 1 < raw.size() && raw.start(h + 1) <= *raw_clash) ++h;
      half_steps = "meets it too, at t = " + support::format_measured(*raw_clash) + " s (transition " +
                   std::to_string(std::min(h / 2 + 1, steps.steps.size())) + ")";
    }
    const std::size_t k = preview::step_at(walk.timeline, *clash);
    std::snprintf(text, sizeof text,
                  "preview motion: meets the scene (a body within 1 cm of a box, or a sole off the floor) at t = %.3f s (%s %zu of %zu, swing height %.2f m): not written; the "
                  "plan's half-step motion %s",
                  *clash, k < steps.steps.size() ? "step" : "final rise after step", k < steps.steps.size() ? k + 1 : k,
                  steps.steps.size(), preview::swing_height(robot, steps, std::min(k, steps.steps.size())),
                  half_steps.c_str());
    out.clear = false;
    out.summary = text;
    return out;
  }
  out.doc = preview::execution_json(robot, generator, steps, walk);
  out.doc["checks"] = checks.to_json(robot);
  out.doc["scene_clear"] = true;
  std::snprintf(text, sizeof text, "preview motion, execution %.2f s (%.2f s a step), clear of the scene, checks %s",
                walk.duration, walk.seconds_per_step(steps.steps.size()), checks.passes(robot) ? "pass" : "FAIL");
  out.summary = text;
  out.samples = std::move(walk.samples);
  return out;
}

// The dynamic filter on the samples of a plan's half-steps, kept only if the filtered motion is
// still clear of the scene body by body, the planners' margin from the boxes (the legs move with
// the waist); TRAJ.json's
// "dynamic_filter" says what it did.
std::string filter_plan_motion(const robot::Robot& robot, const scene::Scene& scene, std::vector<wpg::Sample>& samples,
                               support::Json& doc) {
  const robot::SelfCollision self(robot);
  const std::vector<wpg::Sample> given = samples;
  const wpg::DynamicFilterReport report = wpg::filter_waist(robot, self, samples);
  doc["dynamic_filter"] = report.to_json();
  const scene::Scene clear = discrete::clearance_scene(scene);
  const scene::RobotBoxCollision boxes(robot, clear);
  if (report.scale > 0) {
    if (const std::optional<double> clash = discrete::first_collision(robot, clear, boxes, samples, &self)) {
      samples = given;
      doc["dynamic_filter"]["kept"] = false;
      doc["dynamic_filter"]["meets_the_scene_at_s"] = *clash;
      return "; dynamic filter not kept: the filtered motion meets the scene at t = " + support::format_measured(*clash) + " s";
    }
  }
  doc["dynamic_filter"]["kept"] = report.scale > 0;
  return "; dynamic filter: ZMP deviation " + support::format_measured(1000 * report.deviation_before) + " -> " +
         support::format_measured(1000 * report.deviation_after) + " mm (share " + support::format_measured(report.scale) +
         ")";
}

// The plan's half-steps, raw or smoothed (§5.3.2), and with `filter` after the dynamic filter.
DiscreteMotion halfstep_motion(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan,
                               bool smooth, double smooth_budget, bool filter) {
  wpg::Sequence seq = discrete::plan_walk(robot, plan);
  char text[256];
  if (smooth) {
    const discrete::PlanSmoothing s = discrete::smooth_plan(robot, scene, seq, smooth_budget);
    std::snprintf(text, sizeof text, "smoothing %.2f s (%zu of %zu overlaps set%s); execution %.2f s (raw %.2f s)",
                  s.smoothing_time_s, s.overlaps_set, s.result.searches.size(), s.interrupted ? ", interrupted" : "",
                  s.smoothed_duration_s, s.raw_duration_s);
  } else {
    std::snprintf(text, sizeof text, "raw motion, execution %.2f s", seq.duration());
  }
  DiscreteMotion out;
  out.summary = text;
  out.samples = wpg::sample(robot, seq, robot.gait.sample_dt);
  bool reachable = true;
  for (const auto& s : out.samples) reachable = reachable && s.reachable;
  out.doc = wpg::trajectory_json(robot, discrete::steps_file(robot, plan), seq, smooth, out.samples.size(), reachable);
  if (filter) out.summary += filter_plan_motion(robot, scene, out.samples, out.doc);
  return out;
}

}  // namespace

void check_discrete_motion_options(const DiscreteMotionOptions& o) {
  const bool preview = o.generator == "preview";
  if (!preview && o.generator != "halfstep")
    throw InputError("--generator", "expected halfstep or preview, got '" + o.generator + "'");
  if (preview && (o.smooth || o.dynamic_filter))
    throw InputError("--generator", "preview takes neither --smooth nor --dynamic-filter (they are the half-steps')");
}

DiscreteMotion discrete_motion(const robot::Robot& robot, const scene::Scene& scene, const scene::Plan& plan,
                               const DiscreteMotionOptions& o) {
  check_discrete_motion_options(o);
  if (!plan.found) throw InputError("plan", "has no steps (the planner found no plan)");
  if (o.generator == "preview") return preview_motion(robot, scene, plan);
  return halfstep_motion(robot, scene, plan, o.smooth, o.smooth_budget, o.dynamic_filter);
}

}  // namespace footlab::experiments
