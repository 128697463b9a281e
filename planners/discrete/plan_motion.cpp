#include "planners/discrete/plan_motion.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "planners/discrete/step_verifier.hpp"
#include "planners/discrete/swept_direct.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"

namespace footlab::planners::discrete {

namespace {
constexpr double kOnFloor = 1e-3;  // m: a foot lower than this stands on the floor
}

wpg::StepsFile steps_file(const robot::Robot& robot, const scene::Plan& plan) {
  wpg::StepsFile f;
  f.first_support = plan.first_support;
  bool heights = plan.final_swing_height > 0;
  for (const scene::Step& s : plan.steps) {
    f.steps.push_back({s.x, s.y, s.theta_deg * std::numbers::pi / 180});
    heights = heights || s.swing_height > 0;
  }
  if (!heights) return f;
  // 0 stands for the gait's via_z: make_walk takes every height or none.
  auto height = [&](double h) { return h > 0 ? h : robot.gait.via_z; };
  for (const scene::Step& s : plan.steps) f.swing_heights.push_back(height(s.swing_height));
  f.swing_heights.push_back(height(plan.final_swing_height));
  return f;
}

wpg::Sequence plan_walk(const robot::Robot& robot, const scene::Plan& plan) {
  const wpg::StepsFile f = steps_file(robot, plan);
  return wpg::make_walk(robot, f.first_support, f.steps, wpg::BoundarySolve::at_rest, f.swing_heights);
}

bool motion_free(const robot::Robot& robot, const scene::Scene& scene, const scene::RobotBoxCollision& boxes,
                 const wpg::Sequence& seq, double t_begin, double t_end, const robot::SelfCollision* self) {
  return walk_free(robot, scene, boxes, seq, scene.start, t_begin, t_end, self);
}

bool walk_free(const robot::Robot& robot, const scene::Scene& scene, const scene::RobotBoxCollision& boxes,
               const wpg::Sequence& seq, const scene::Footprint& start, double t_begin, double t_end,
               const robot::SelfCollision* self) {
  const double dt = robot.gait.sample_dt;
  return !first_collision(robot, scene, boxes, wpg::sample(robot, seq, dt, std::ceil(t_begin / dt - 1e-9) * dt, t_end), self,
                          start);
}

std::optional<double> first_collision(const robot::Robot& robot, const scene::Scene& scene,
                                      const scene::RobotBoxCollision& boxes, const std::vector<wpg::Sample>& samples,
                                      const robot::SelfCollision* self) {
  return first_collision(robot, scene, boxes, samples, self, scene.start);
}

std::optional<double> first_collision(const robot::Robot& robot, const scene::Scene& scene,
                                      const scene::RobotBoxCollision& boxes, const std::vector<wpg::Sample>& samples,
                                      const robot::SelfCollision* self, const scene::Footprint& start) {
  const double yaw0 = start.theta_deg * std::numbers::pi / 180, c = std::cos(yaw0), s = std::sin(yaw0);
  scene::RobotBoxCollision::Sweep sweep(robot, boxes);  // consecutive samples: carried bounds
  std::optional<wpg::KinematicScan> kinematic;
  if (self) kinematic.emplace(robot, *self);
  robot::BodyFrames frames;  // of the sample, in the walk's frame
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const wpg::Sample& sample = samples[i];
    if (!sample.reachable) return sample.t;
    for (Side side : {Side::left, Side::right}) {
      const Eigen::Vector4d& f = sample.state.foot[static_cast<int>(side)];
      if (f.z() >= kOnFloor) continue;
      const scene::Footprint world{side, start.x + c * f.x() - s * f.y(), start.y + s * f.x() + c * f.y(),
                                   start.theta_deg + f.w() * 180 / std::numbers::pi};
      if (!scene::sole_free(scene, robot, world)) return sample.t;
    }
    if (i == 0) frames = robot::body_frames(robot, wpg::waist_pose(robot, sample.state), sample.q);
    else wpg::next_body_frames(robot, samples[i - 1], sample, frames);  // only what changed
    if (sweep.collides(scene::to_world(start, frames))) return sample.t;
    if (kinematic) {
      kinematic->add(sample, frames);
      if (!kinematic->summary().feasible()) return sample.t;
    }
  }
  return std::nullopt;
}

std::size_t lower_swings(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
                         scene::Plan& plan) {
  if (!plan.found || plan.steps.empty() || model.single_height()) return 0;
  // The exact check of the planners (boxes grown by §5.1.2's 1 cm on every side): a lowered swing
  // keeps the clearance the planner asked of the raised one. The half-steps rest between two
  // transitions, so a swing's motion is that of the two transitions it spans.
  const StepVerifier verifier(robot, scene, model, kThesisMargin);
  const std::size_t n = plan.steps.size();
  // Swing k lands step k (k = n: the final rise); it rises in transition k - 1 and comes down in
  // transition k.
  auto height = [&](std::size_t k) -> double& { return k < n ? plan.steps[k].swing_height : plan.final_swing_height; };
  std::size_t lowered = 0;
  for (std::size_t k = 1; k <= n; ++k) {
    for (double h : model.heights()) {
      if (h >= height(k)) break;
      const auto rise = model.find(plan.steps[k - 1], plan.footprints[k - 1].foot, {height(k - 1), h});
      if (!rise || !verifier.free(plan.footprints[k - 1], *rise)) continue;
      if (k < n) {
        const auto fall = model.find(plan.steps[k], plan.footprints[k].foot, {h, height(k + 1)});
        if (!fall || !verifier.free(plan.footprints[k], *fall)) continue;
      }
      height(k) = h;
      ++lowered;
      break;
    }
  }
  return lowered;
}

scene::Scene clearance_scene(const scene::Scene& scene) { return scene::grow_boxes(scene, kThesisMargin); }

PlanSmoothing smooth_plan(const robot::Robot& robot, const scene::Scene& scene, wpg::Sequence& seq,
                          double time_budget_s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const robot::SelfCollision self(robot);
  // The real bodies kept the planners' margin away from the boxes, as in the exact check of the
  // steps: the raw plan (overlap 0) passes it, so the smoothing is never worse than the raw plan.
  const scene::Scene clear = clearance_scene(scene);
  const scene::RobotBoxCollision boxes(robot, clear);
  const wpg::TrajectoryCheck kinematic = wpg::kinematic_check(robot, self);
  const wpg::TrajectoryCheck check = [&](const wpg::Sequence& s, double a, double b) {
    return motion_free(robot, clear, boxes, s, a, b) && kinematic(s, a, b);
  };
  wpg::SmoothingOptions options;
  options.stop = [&] { return elapsed() >= time_budget_s; };
  PlanSmoothing out;
  out.raw_duration_s = seq.duration();
  out.result = wpg::smooth(robot, seq, check, options);
  out.smoothing_time_s = elapsed();
  out.smoothed_duration_s = seq.duration();
  for (const auto& search : out.result.searches) {
    out.interrupted = out.interrupted || search.interrupted;
    if (search.delta > 0) ++out.overlaps_set;
  }
  return out;
}

void write_motion(const std::filesystem::path& csv, const robot::Robot& robot, const scene::Plan& plan,
                  const scene::Scene& scene, const wpg::Sequence& seq, bool smoothed) {
  const std::vector<wpg::Sample> samples = wpg::sample(robot, seq, robot.gait.sample_dt);
  bool reachable = true;
  for (const auto& s : samples) reachable = reachable && s.reachable;
  write_motion(csv, robot, scene, samples,
               wpg::trajectory_json(robot, steps_file(robot, plan), seq, smoothed, samples.size(), reachable));
}

void write_motion(const std::filesystem::path& csv, const robot::Robot& robot, const scene::Scene& scene,
                  const std::vector<wpg::Sample>& samples, support::Json doc) {
  // The walk is in the frame of the start's support foot; the file in the scene's.
  wpg::write_trajectory_csv(csv, robot, samples, walk_frame(scene));
  const std::filesystem::path json = support::beside(csv, ".json");
  doc = in_scene_frame(std::move(doc), scene);
  doc["csv"] = csv.string();
  support::write_file_atomic(json, doc.dump(1) + "\n");
}

wpg::Placement walk_frame(const scene::Scene& scene) {
  return {scene.start.x, scene.start.y, scene.start.theta_deg * std::numbers::pi / 180};
}

support::Json in_scene_frame(support::Json doc, const scene::Scene& scene) {
  doc["frame"] = "scene";
  doc["start"] = {{"support", robot::to_string(scene.start.foot)}, {"x", scene.start.x}, {"y", scene.start.y},
                  {"theta_deg", scene.start.theta_deg}};
  return doc;
}

}  // namespace footlab::planners::discrete
