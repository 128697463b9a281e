// Claim transition-model: the 15 x 8 x 5 grid of §5.1.1 and the points kept (cf. Fig. 5.2).
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/wpg/claims.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/files.hpp"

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

support::ClaimResult run_transition_model(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const TransitionGrid grid;  // the thesis's grid at both scales: 600 transitions take about a second
  const std::vector<TransitionVerdict> v = evaluate_grid(robot, grid, ctx.jobs, ctx.progress);
  support::CsvTable csv({"x_m", "y_m", "theta_deg", "reachable", "min_self_distance_m", "min_joint_margin_rad", "kept"});
  std::size_t kept = 0, unreachable = 0, collide = 0, limits = 0;
  for (const TransitionVerdict& t : v) {
    kept += t.kept;
    unreachable += !t.reachable;
    collide += t.reachable && t.min_self_distance <= 0;
    limits += t.reachable && t.min_joint_margin < 0;
    csv.add_row({t.step.x, t.step.y, t.step.yaw / kDeg, static_cast<long long>(t.reachable), t.min_self_distance,
                 t.min_joint_margin, static_cast<long long>(t.kept)});
  }
  csv.write(ctx.artifact("transitions.csv"));
  support::write_file_atomic(ctx.artifact("MODEL.json"), model_json(robot, grid, v).dump(1) + "\n");
  figure_5_2(robot, grid, v, ctx.artifact("fig5_2_transition_model.svg"));

  support::ClaimResult r;
  r.artifacts = {"fig5_2_transition_model.svg", "transitions.csv", "MODEL.json"};
  const double rel = (static_cast<double>(kept) - kThesisKept) / kThesisKept;
  char line[256];
  std::snprintf(line, sizeof line, "%zu of %zu grid transitions kept (thesis: %d of 600), %+.0f%%", kept, grid.size(),
                kThesisKept, 100 * rel);
  r.ours = line;
  r.comparisons = {{"transitions kept", "276 of 600", std::to_string(kept) + " of " + std::to_string(grid.size())},
                   {"rejected: IK out of reach", "not stated", std::to_string(unreachable)},
                   {"rejected: self-collision", "not stated", std::to_string(collide)},
                   {"rejected: joint limits", "not stated", std::to_string(limits)}};
  r.measured = {{"kept", kept}, {"grid", grid.size()}, {"unreachable", unreachable}, {"self_collision", collide},
                {"joint_limits", limits}, {"thesis_kept", kThesisKept}, {"relative_difference", rel},
                {"grid_spec", grid.to_json()}};
  r.details =
      "Each grid point is a downward then an upward half-step from Q_left, sampled at 5 ms with the analytic IK; it "
      "is kept when every sample is reachable, within the joint limits, and free of self-collision between "
      "non-adjacent links (FCL on the capsules and boxes of planners/robot/hrp2.yaml). The counts depend on the "
      "collision shapes, joint limits and via-point posture, which are assumed (HRP-2's are not in the thesis); "
      "we call the count reproduced when it is within 5% of 276 (a count is exact; a larger gap says that our "
      "assumed robot is not the thesis's).";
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
