// Claim transition-model: the 15 x 8 x 5 grid of §5.1.1 and the points kept (cf. Fig. 5.2).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/wpg/claims.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"
#include "support/parallel.hpp"

namespace footlab::planners::wpg {

namespace {

constexpr double kDeg = std::numbers::pi / 180;
constexpr int kThesisKept = 276;

// One panel per theta, side by side: grid points in grey, kept points in colour, the support
// (left) foot at each panel's origin.
void figure_5_2(const robot::Robot& robot, const TransitionGrid& grid, const std::vector<TransitionVerdict>& v,
                const std::filesystem::path& path) {
  support::Scene scene;
  const double panel = 0.95;
  for (int it = 0; it < grid.theta_deg.count; ++it) {
    const double ox = it * panel;
    const double L = robot.legs.foot_length / 2, W = robot.legs.foot_width / 2;
    support::Style foot;
    foot.stroke = support::Color{0.3, 0.3, 0.3, 1};
    foot.fill = support::Color{0.8, 0.8, 0.8, 0.6};
    scene.box({ox - L, -W}, {ox + L, W}, foot);
    char label[64];
    std::snprintf(label, sizeof label, "theta = %+.0f deg", grid.theta_deg.value(it));
    support::Style text;
    scene.label({ox - 0.3, 0.15}, label, text, 13);
  }
  for (const TransitionVerdict& t : v) {
    const int it = static_cast<int>(std::lround((t.step.yaw / kDeg - grid.theta_deg.lo) /
                                                ((grid.theta_deg.hi - grid.theta_deg.lo) / (grid.theta_deg.count - 1))));
    support::Style s;
    s.stroke.reset();
    if (t.kept) {
      s.fill = support::palette(static_cast<std::size_t>(it));
      s.point_radius = 3.5;
    } else {
      s.fill = support::Color{0.75, 0.75, 0.75, 1};
      s.point_radius = 1.5;
    }
    scene.point({it * panel + t.step.x, t.step.y}, s);
  }
  scene.set_title("Transition model: kept (x, y) per theta, left support foot at each panel's origin (cf. Fig. 5.2)");
  scene.save(path, 1100);
}

// Both feet's heights along one transition, raw and smoothed (cf. Fig. 5.7).
void figure_transition_swing(const robot::Robot& robot, const Placement& step, const std::filesystem::path& path) {
  const robot::SelfCollision collision(robot);
  const Sequence raw = make_walk(robot, Side::left, {step});
  Sequence smoothed = raw;
  smooth(robot, smoothed, kinematic_check(robot, collision));
  support::LinePlot plot;
  char title[160];
  std::snprintf(title, sizeof title, "Transition (%.2f, %.2f, %.0f deg): feet heights, raw and smoothed (cf. Fig. 5.7)",
                step.x, step.y, step.yaw / kDeg);
  plot.title = title;
  plot.x_label = "t (s)";
  plot.y_label = "foot height (m)";
  int i = 0;
  for (const Sequence* s : {&raw, static_cast<const Sequence*>(&smoothed)})
    for (Side f : {Side::right, Side::left}) {
      std::vector<double> t, z;
      for (double u = 0; u <= s->duration() + 1e-9; u += 0.005) {
        t.push_back(u);
        z.push_back(s->at(u).foot[static_cast<int>(f)][2]);
      }
      auto& series = plot.add(std::string(s == &raw ? "raw, " : "smoothed, ") + robot::to_string(f) + " foot", t, z,
                              support::Series::Style::line);
      series.color = support::palette(static_cast<std::size_t>(f == Side::right ? 0 : 1));
      series.dashed = s == &raw;
      ++i;
    }
  plot.add("h_clear", {0, raw.duration()}, {robot.gait.h_clear, robot.gait.h_clear}, support::Series::Style::line).color =
      support::Color{0.5, 0.5, 0.5, 1};
  plot.series.back().dashed = true;
  plot.save(path);
}

support::ClaimResult run_transition_model(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const TransitionGrid grid;  // the thesis's grid at both scales: 600 transitions take about a second
  const std::vector<TransitionVerdict> v = evaluate_grid(robot, grid, ctx.jobs, ctx.progress);
  // The ZMP's margin in the support polygon along each raw transition (5 ms).
  std::vector<double> margin(v.size());
  support::parallel_for(v.size(), ctx.jobs, [&](std::size_t i) {
    margin[i] = min_zmp_support_margin(robot, make_walk(robot, Side::left, {v[i].step})).min_margin;
  });
  support::CsvTable csv({"x_m", "y_m", "theta_deg", "reachable", "min_self_distance_m", "min_joint_margin_rad",
                         "min_zmp_margin_m", "kept"});
  std::size_t kept = 0, unreachable = 0, collide = 0, limits = 0, below_margin = 0;
  double min_margin = 1e9;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const TransitionVerdict& t = v[i];
    kept += t.kept;
    unreachable += !t.reachable;
    collide += t.reachable && t.min_self_distance <= 0;
    limits += t.reachable && t.min_self_distance > 0 && t.min_joint_margin < 0;
    if (t.kept) {
      min_margin = std::min(min_margin, margin[i]);
      below_margin += margin[i] < robot.gait.zmp_margin;
    }
    csv.add_row({t.step.x, t.step.y, t.step.yaw / kDeg, static_cast<long long>(t.reachable), t.min_self_distance,
                 t.min_joint_margin, margin[i], static_cast<long long>(t.kept)});
  }
  figure_transition_swing(robot, {0.2, -0.22, 10 * kDeg}, ctx.artifact("transition_swing_height.png"));
  csv.write(ctx.artifact("transitions.csv"));
  support::write_file_atomic(ctx.artifact("MODEL.json"), model_json(robot, grid, v).dump(1) + "\n");
  figure_5_2(robot, grid, v, ctx.artifact("fig5_2_transition_model.svg"));

  support::ClaimResult r;
  r.artifacts = {"fig5_2_transition_model.svg", "transition_swing_height.png", "transitions.csv", "MODEL.json"};
  const double rel = (static_cast<double>(kept) - kThesisKept) / kThesisKept;
  char line[256];
  std::snprintf(line, sizeof line, "%zu of %zu grid transitions kept (thesis: %d of 600), %+.0f%%", kept, grid.size(),
                kThesisKept, 100 * rel);
  r.ours = line;
  r.comparisons = {{"transitions kept", "276 of 600", std::to_string(kept) + " of " + std::to_string(grid.size())},
                   {"rejected: IK out of reach", "not stated", std::to_string(unreachable)},
                   {"rejected: self-collision", "not stated", std::to_string(collide)},
                   {"rejected: joint limits", "not stated", std::to_string(limits)},
                   {"smallest ZMP margin in the support polygon over the kept transitions", "not stated",
                    std::to_string(min_margin * 1000).substr(0, 5) + " mm"},
                   {"kept transitions with the ZMP less than zmp_margin inside", "not stated", std::to_string(below_margin)}};
  r.measured = {{"kept", kept}, {"grid", grid.size()}, {"unreachable", unreachable}, {"self_collision", collide},
                {"joint_limits", limits}, {"thesis_kept", kThesisKept},
                {"min_zmp_margin_kept_m", min_margin}, {"kept_below_zmp_margin", below_margin},
                {"zmp_margin_m", robot.gait.zmp_margin}, {"gait", robot.to_json()["gait"]}, {"relative_difference", rel},
                {"grid_spec", grid.to_json()}};
  r.details =
      "Each grid point is a downward then an upward half-step from Q_left, each at rest at both ends, sampled at 5 ms "
      "with the analytic IK (the counts by reason are exclusive: out of reach first, then self-collision, then joint "
      "limits); it "
      "is kept when every sample is reachable, within the joint limits, and free of self-collision between "
      "non-adjacent links (FCL on the capsules and boxes of planners/robot/hrp2.yaml). The counts depend on the "
      "collision shapes, joint limits and via-point posture, which are assumed (HRP-2's are not in the thesis); "
      "we call the count reproduced when it is within 5% of 276 (a count is exact; a larger gap says that our "
      "assumed robot is not the thesis's). Beside the thesis's criterion, the ZMP's distance inside the support polygon "
      "(the hull of the soles on the ground) is measured along every transition: the at-rest ZMP shift leaves the "
      "segment between the feet by 0.35 times its length (lipm.hpp), so wide steps bring it near the sole's edge.";
  if (std::abs(rel) <= 0.05) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    char reason[200];
    std::snprintf(reason, sizeof reason,
                  "%zu kept against 276 (%+.0f%%): HRP-2's collision shapes, joint limits and via-point posture are "
                  "not in the thesis, ours are assumed (planners/robot/hrp2.yaml)",
                  kept, 100 * rel);
    r.reason = reason;
  }
  return r;
}

}  // namespace

support::Claim transition_model_claim() {
  return {"transition-model", "§5.1.1, Fig. 5.2", "Transition model on a 15 x 8 x 5 grid",
          "Of the 600 grid points over x in [-0.35, 0.35] m, y in [-0.37, -0.02] m, theta in [-30, 30] deg, 276 "
          "have no self-collision and no joint-limit violation; they form the transition model",
          run_transition_model};
}

}  // namespace footlab::planners::wpg
