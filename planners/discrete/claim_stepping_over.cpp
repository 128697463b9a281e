// Claim ch5-stepping-over (§5.3, Fig. 5.8-5.9): HRP-2 steps over a bar 5 cm above the floor
// (section 8 x 8 cm) and over a cable 10 cm above the floor; we add a bar of 8 x 8 cm lying on
// the floor. Each spans its corridor, so the robot must step over it. Planned by the RRT with the
// swept volumes of every kept pair of the gait's swing heights (a swing goes high only where the
// planner needs it), smoothed (§5.3.2), and the raw and smoothed motions checked body by body:
// every link's FCL shape of the robot file against every box at every 5 ms sample, the soles on
// the floor against the holes and bounds.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/discrete/claim_common.hpp"
#include "planners/discrete/claim_motions.hpp"
#include "planners/discrete/plan_motion.hpp"
#include "planners/discrete/plan_view.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "planners/robot/link_geometry.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/figure.hpp"
#include "support/text.hpp"

namespace footlab::planners::discrete {

namespace {



// The x-z outline of one leg's foot box and shin capsule axis at one sample, in the world, when
// that foot is in the air above the obstacle's stretch of floor (x in [x0, x1]): the side view of
// Fig. 5.9. Returns whether it drew.
bool draw_swing_leg(support::Scene& fig, const robot::Robot& robot, const robot::BodyFrames& f, Side side, double x0,
                    double x1, double z_offset, const support::Style& style) {
  const int foot = side == Side::left ? robot::left_foot : robot::right_foot;
  const int shin = side == Side::left ? robot::left_shin : robot::right_shin;
  const robot::Pose box = f.link[foot] * robot::link_geometry_offset(robot, foot);
  const Eigen::Vector3d half = robot.foot_box.size / 2;
  double lo = 1e9, hi = -1e9, bottom = 1e9, top = -1e9;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d p =
        box.apply({c & 1 ? half.x() : -half.x(), c & 2 ? half.y() : -half.y(), c & 4 ? half.z() : -half.z()});
    lo = std::min(lo, p.x()), hi = std::max(hi, p.x()), bottom = std::min(bottom, p.z()), top = std::max(top, p.z());
  }
  if (bottom < 1e-3 || hi < x0 || lo > x1) return false;
  fig.box({lo, bottom + z_offset}, {hi, top + z_offset}, style);
  const Eigen::Vector3d a = f.link[shin].apply({0, 0, -robot.shin_capsule.from});
  const Eigen::Vector3d b = f.link[shin].apply({0, 0, -robot.shin_capsule.to});
  fig.polyline({{a.x(), a.z() + z_offset}, {b.x(), b.z() + z_offset}}, style);
  return true;
}

// Fig. 5.9: the swing feet and shins over the obstacle, side view, raw (top) and smoothed
// (bottom), every 40 ms.
void side_view(const robot::Robot& robot, const scene::Scene& scene, const wpg::Sequence& raw,
               const wpg::Sequence& smoothed, const std::string& title, const std::filesystem::path& path) {
  support::Scene fig;
  const scene::Box& bar = scene.boxes.front();
  const double bar_x0 = bar.centre.x() - bar.size.x() / 2, bar_x1 = bar.centre.x() + bar.size.x() / 2;
  const double offset = 0.5;  // the smoothed motion drawn this much lower
  int panel = 0;
  for (const wpg::Sequence* seq : {&raw, &smoothed}) {
    const double dz = panel == 0 ? 0 : -offset;
    support::Style floor;
    floor.stroke = support::Color{0.4, 0.4, 0.4, 1};
    fig.polyline({{bar_x0 - 0.35, dz}, {bar_x1 + 0.35, dz}}, floor);
    support::Style obstacle;
    obstacle.fill = support::Color{0.85, 0.3, 0.2, 0.8};
    fig.box({bar_x0, bar.bottom() + dz}, {bar_x1, bar.top() + dz}, obstacle);
    for (const wpg::Sample& s : wpg::sample(robot, *seq, 0.04)) {
      if (!s.reachable) continue;
      const robot::BodyFrames f =
          scene::to_world(scene.start, robot::body_frames(robot, wpg::waist_pose(robot, s.state), s.q));
      for (Side side : {Side::left, Side::right}) {
        support::Style leg;
        leg.stroke = support::palette(side == Side::left ? 0 : 1);
        leg.line_width = 0.8;
        draw_swing_leg(fig, robot, f, side, bar_x0 - 0.05, bar_x1 + 0.05, dz, leg);
      }
    }
    support::Style text;
    fig.label({bar_x0 - 0.35, dz + 0.4}, panel == 0 ? "raw (left leg blue, right leg red)" : "smoothed", text, 14);
    ++panel;
  }
  fig.set_title(title);
  fig.save(path, 1000);
}

struct SceneOutcome {
  std::size_t plans = 0, found = 0, raw_free = 0, smoothed_free = 0, high_swings = 0, high_drawn = 0;
  double mean_steps = 0, lower_bound = 0, mean_raw_s = 0, mean_smoothed_s = 0, mean_time_s = 0;
};

support::ClaimResult run(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  double build_s = 0;
  const auto volumes = claim_volumes(ctx, &build_s, true);
  const TransitionModel model = model_of(*volumes);
  const std::size_t trials = stepping_over_trials(ctx);
  const Termination budget = stepping_over_budget(ctx);
  support::ClaimResult r;
  support::CsvTable table({"scene", "lower_legs", "seed", "found", "steps", "steps_lower_bound", "high_swings", "time_s",
                           "collision_checks", "raw_motion_free", "smoothed_motion_free", "raw_duration_s",
                           "smoothed_duration_s"});
  // The thesis's lower-leg test (the swept-volume approximation) and, beside it, the exact one it
  // approximates (the distance to the bodies at every sample of the transition).
  const LowerLegModel direct = LowerLegModel::direct(robot, model, ctx.jobs);
  bool all_swept = true, all_direct = true;
  std::size_t scene_index = 0, figure_index = 0;
  for (const SteppingScene& spec : stepping_over_scenes())
    for (const bool swept : {true, false}) {
    const scene::Scene scene = scene::read_scene(scene::example_path(spec.file), robot);
    const char* mode = swept ? "swept volumes" : "direct distances";
    const SimpleSetup setup(robot, scene, model, swept ? LowerLegModel::approximate(volumes) : direct, kSteppingPointSpacing,
                            ctx.jobs);
    const auto runs = run_trials(ctx, setup, "rrt", trials, budget,
                                 std::string("stepping over: ") + spec.file + ", " + mode);
    SceneOutcome o;
    o.plans = runs.size();
    o.lower_bound = std::ceil((std::hypot(scene.goal.x - scene.start.x, scene.goal.y - scene.start.y) - scene.goal.radius) /
                              model.reach());
    const scene::Scene clear = clearance_scene(scene);  // the bodies 1 cm from the boxes
    const scene::RobotBoxCollision boxes(robot, clear);
    bool figure_drawn = false;
    for (const SolveResult& run : runs) {
      const scene::Plan& plan = run.plan;
      o.mean_time_s += plan.time_s / static_cast<double>(runs.size());
      bool raw_ok = false, smooth_ok = false;
      double raw_s = 0, smooth_s = 0;
      std::size_t high = 0;
      if (plan.found) {
        ++o.found;
        for (const scene::Step& s : plan.steps) o.high_drawn += s.swing_height > robot.gait.via_z;
        const PlanMotions motions = plan_motions(robot, scene, plan, &model);
        const scene::Plan& lowered = motions.plan;
        for (const scene::Step& s : lowered.steps) high += s.swing_height > robot.gait.via_z;
        const wpg::Sequence& raw = motions.raw;
        const wpg::Sequence& smoothed = motions.smoothed;
        raw_ok = motion_free(robot, clear, boxes, raw, 0, raw.duration());
        smooth_ok = motion_free(robot, clear, boxes, smoothed, 0, smoothed.duration());
        raw_s = raw.duration(), smooth_s = smoothed.duration();
        o.raw_free += raw_ok, o.smoothed_free += smooth_ok, o.high_swings += high;
        o.mean_steps += static_cast<double>(plan.steps.size());
        o.mean_raw_s += raw_s, o.mean_smoothed_s += smooth_s;
        if (!figure_drawn) {
          char title[240];
          std::snprintf(title, sizeof title, "%s, %s: side view (cf. Fig. 5.9)", spec.label,
                        mode);
          const std::string name = "side_view_" + std::to_string(figure_index++) + ".png";
          side_view(robot, scene, raw, smoothed, title, ctx.artifact(name));
          r.artifacts.push_back(name);
          for (const std::string& a : plan_view_artifacts(ctx, "walk_" + std::to_string(figure_index - 1), robot, scene,
                                                          lowered, smoothed, std::string(spec.label) + ", " + mode))
            r.artifacts.push_back(a);
          figure_drawn = true;
        }
      }
      table.add_row({spec.file, mode, std::to_string(plan.seed), static_cast<long long>(plan.found),
                     static_cast<long long>(plan.steps.size()), o.lower_bound, static_cast<long long>(high), plan.time_s,
                     static_cast<long long>(plan.collision_checks), static_cast<long long>(raw_ok),
                     static_cast<long long>(smooth_ok), raw_s, smooth_s});
    }
    if (o.found) o.mean_steps /= o.found, o.mean_raw_s /= o.found, o.mean_smoothed_s /= o.found;
    const bool ok = o.found == o.plans && o.raw_free == o.found && o.smoothed_free == o.found;
    (swept ? all_swept : all_direct) &= ok;
    const std::string what = std::string(spec.label) + ", " + mode;
    r.comparisons.push_back({what + ": plans found, motions clear of the box (raw / smoothed)",
                             scene_index < 2 ? "stepped over by HRP-2" : "not in the thesis",
                             std::to_string(o.found) + " of " + std::to_string(o.plans) + ", " + std::to_string(o.raw_free) +
                                 " / " + std::to_string(o.smoothed_free)});
    r.comparisons.push_back({what + ": mean steps (lower bound: distance / longest step)", "not stated",
                             support::format_measured(o.mean_steps) + " (" + support::format_measured(o.lower_bound) + ")"});
    r.comparisons.push_back({what + ": swings above via_z, as drawn by the RRT and after lowering", "not stated",
                             std::to_string(o.high_drawn) + " -> " + std::to_string(o.high_swings)});
    r.measured[spec.file][swept ? "swept" : "direct"] = {{"plans", o.plans},           {"found", o.found},
                             {"raw_free", o.raw_free},     {"smoothed_free", o.smoothed_free},
                             {"mean_steps", o.mean_steps}, {"steps_lower_bound", o.lower_bound},
                             {"high_swings", o.high_swings}, {"high_swings_drawn", o.high_drawn},
                             {"mean_time_s", o.mean_time_s},
                             {"mean_raw_duration_s", o.mean_raw_s}, {"mean_smoothed_duration_s", o.mean_smoothed_s}};
    r.ours += std::string(r.ours.empty() ? "" : "; ") + spec.file + " (" + mode + "): " + std::to_string(o.found) +
              "/" + std::to_string(o.plans) + " found, " + std::to_string(o.smoothed_free) + " clear after smoothing";
    if (!swept) ++scene_index;
  }
  table.write(ctx.artifact("stepping_over.csv"));
  r.artifacts.push_back("stepping_over.csv");
  r.measured["swept_volumes"] = volumes->size();
  r.measured["swept_build_s"] = build_s;
  r.measured["swing_heights"] = robot.gait.swing_heights;
  r.details = "Swept volumes of every kept pair (down, up) of the via-point heights " +
              support::format_measured(robot.gait.swing_heights.front()) + "-" +
              support::format_measured(robot.gait.swing_heights.back()) + " m (" + std::to_string(volumes->size()) +
              " volumes, " + (ctx.quick() ? "the coarse build" : "the full build") +
              "); the RRT (Algorithm 3) chooses each transition's swing among those that bring down the swing the "
              "previous one raised, at random; each swing is then lowered to the lowest height at which the real "
              "bodies stay clear (lower_swings). Obstacle points every 2 cm. Each found plan's raw walk and its "
              "smoothing (§5.3.2, the real bodies against the boxes) are checked at every 5 ms sample: every link of the robot file "
              "(waist box, thigh and shin capsules, foot boxes) against every box grown by the 1 cm margin by FCL (so "
              "that no body comes nearer a box than the margin, between the samples too), and every sole on the floor "
              "against the holes and bounds. The long steps lower the waist during their swings (waist_drop.hpp).";
  if (all_swept) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = all_direct ? "with the swept-volume approximation a scene was not solved in every trial (the exact "
                            "lower-leg test solves all three, every motion clear)"
                          : "a scene was not solved in every trial, or a planned motion met a box (see the comparisons)";
  }
  return r;
}

}  // namespace

support::Claim stepping_over_claim() {
  return {"ch5-stepping-over", "§5.3, Fig. 5.8-5.9", "stepping over a bar and a cable that span the corridor",
          "HRP-2 steps over a bar 5 cm above the floor (section 8 x 8 cm) and a cable 10 cm above the floor, "
          "planned with swept volumes",
          run};
}

}  // namespace footlab::planners::discrete
