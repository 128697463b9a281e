#include "planners/discrete/plan_motion.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/files.hpp"

namespace footlab::planners::discrete {

namespace {
constexpr double kOnFloor = 1e-3;  // m: a foot lower than this stands on the floor
}

wpg::StepsFile steps_file(const scene::Plan& plan) {
  wpg::StepsFile f;
  f.first_support = plan.first_support;
  for (const scene::Step& s : plan.steps) f.steps.push_back({s.x, s.y, s.theta_deg * std::numbers::pi / 180});
  return f;
}

wpg::Sequence plan_walk(const robot::Robot& robot, const scene::Plan& plan) {
  const wpg::StepsFile f = steps_file(plan);
  return wpg::make_walk(robot, f.first_support, f.steps);
}

bool motion_free(const robot::Robot& robot, const scene::Scene& scene, const scene::RobotBoxCollision& boxes,
                 const wpg::Sequence& seq, double t_begin, double t_end, const robot::SelfCollision* self) {
  const double dt = robot.gait.sample_dt;
  const scene::Footprint& start = scene.start;
  const double yaw0 = start.theta_deg * std::numbers::pi / 180, c = std::cos(yaw0), s = std::sin(yaw0);
  scene::RobotBoxCollision::Sweep sweep(robot, boxes);  // consecutive samples: carried bounds
  std::optional<wpg::KinematicScan> kinematic;
  if (self) kinematic.emplace(robot, *self);
  const std::vector<wpg::Sample> samples = wpg::sample(robot, seq, dt, std::ceil(t_begin / dt - 1e-9) * dt, t_end);
  robot::BodyFrames frames;  // of the sample, in the walk's frame
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const wpg::Sample& sample = samples[i];
    if (!sample.reachable) return false;
    for (Side side : {Side::left, Side::right}) {
      const Eigen::Vector4d& f = sample.state.foot[static_cast<int>(side)];
      if (f.z() >= kOnFloor) continue;
      const scene::Footprint world{side, start.x + c * f.x() - s * f.y(), start.y + s * f.x() + c * f.y(),
                                   start.theta_deg + f.w() * 180 / std::numbers::pi};
      if (!scene::sole_free(scene, robot, world)) return false;
    }
    if (i == 0) frames = robot::body_frames(robot, wpg::waist_pose(robot, sample.state), sample.q);
    else wpg::next_body_frames(robot, samples[i - 1], sample, frames);  // only what changed
    if (sweep.collides(scene::to_world(start, frames))) return false;
    if (kinematic) {
      kinematic->add(sample, frames);
      if (!kinematic->summary().feasible()) return false;
    }
  }
  return true;
}

PlanSmoothing smooth_plan(const robot::Robot& robot, const scene::Scene& scene, wpg::Sequence& seq,
                          double time_budget_s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  const robot::SelfCollision self(robot);
  const scene::RobotBoxCollision boxes(robot, scene);
  const wpg::TrajectoryCheck kinematic = wpg::kinematic_check(robot, self);
  const wpg::TrajectoryCheck check = [&](const wpg::Sequence& s, double a, double b) {
    return motion_free(robot, scene, boxes, s, a, b) && kinematic(s, a, b);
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

PlanMotion plan_motion(const robot::Robot& robot, const scene::Plan& plan, const scene::Scene& scene,
                       const wpg::Sequence& seq, bool smoothed) {
  PlanMotion m;
  m.samples = wpg::sample(robot, seq, robot.gait.sample_dt);
  bool reachable = true;
  for (const auto& s : m.samples) reachable = reachable && s.reachable;
  m.doc = wpg::trajectory_json(robot, steps_file(plan), seq, smoothed, m.samples.size(), reachable);
  m.doc["start"] = {{"support", robot::to_string(scene.start.foot)}, {"x", scene.start.x}, {"y", scene.start.y},
                    {"theta_deg", scene.start.theta_deg}};
  return m;
}

void write_motion(const std::filesystem::path& csv, const robot::Robot& robot, const scene::Plan& plan,
                  const scene::Scene& scene, const wpg::Sequence& seq, bool smoothed) {
  PlanMotion m = plan_motion(robot, plan, scene, seq, smoothed);
  wpg::write_trajectory_csv(csv, robot, m.samples);
  std::filesystem::path json = csv;
  json.replace_extension(".json");
  m.doc["csv"] = csv.string();
  support::write_file_atomic(json, m.doc.dump(1) + "\n");
}

}  // namespace footlab::planners::discrete
