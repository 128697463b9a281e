// Claim transition-model: the 15 x 8 x 5 grid of §5.1.1 and the points kept (cf. Fig. 5.2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/wpg/claims.hpp"
#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/transition_model.hpp"
#include "planners/wpg/waist_drop.hpp"
#include "support/csv.hpp"
#include "support/text.hpp"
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

// Why the grid points are rejected, first reason first (exclusive counts).
struct Reasons {
  std::size_t kept = 0, unreachable = 0, self_collision = 0, joint_limits = 0, zmp_margin = 0;
  double min_margin_kept = 1e9;
};
Reasons reasons(const robot::Robot& robot, const std::vector<TransitionVerdict>& v, double down, double up) {
  Reasons r;
  for (const TransitionVerdict& t : v) {
    if (t.down_height != down || t.up_height != up) continue;
    r.kept += t.kept;
    r.unreachable += !t.reachable;
    r.self_collision += t.reachable && t.min_self_distance <= 0;
    r.joint_limits += t.reachable && t.min_self_distance > 0 && t.min_joint_margin < 0;
    r.zmp_margin += t.reachable && t.min_self_distance > 0 && t.min_joint_margin >= 0 &&
                    t.min_zmp_margin < robot.gait.zmp_margin;
    if (t.kept) r.min_margin_kept = std::min(r.min_margin_kept, t.min_zmp_margin);
  }
  return r;
}

// The distance between the multibody ZMP and the planned one along two straight transitions, as
// generated and after the dynamic filter, with the filter's waist offset: a short step, filtered
// in full, and the longest stride, which the legs' reach stops short.
void figure_dynamic_filter(const robot::Robot& robot, const std::filesystem::path& path) {
  const robot::SelfCollision collision(robot);
  support::LinePlot plot;
  plot.title = "Multibody ZMP to planned ZMP: generated (dashed), filtered (solid)";
  plot.x_label = "t (s)";
  plot.y_label = "mm";
  std::size_t colour = 0;
  for (const Placement& step : {Placement{0.20, -0.22, 0}, Placement{0.35, -0.22, 0}}) {
    std::vector<Sample> samples = sample(robot, make_walk(robot, Side::left, {step}), robot.gait.sample_dt);
    const std::vector<Sample> given = samples;
    filter_waist(robot, collision, samples);
    const std::vector<Eigen::Vector2d> before = multibody_zmp(robot, given), after = multibody_zmp(robot, samples);
    std::vector<double> t, d0, d1, offset;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      t.push_back(samples[i].t);
      d0.push_back(1000 * (before[i] - given[i].state.zmp).norm());
      d1.push_back(1000 * (after[i] - samples[i].state.zmp).norm());
      offset.push_back(1000 * samples[i].state.waist_offset.norm());
    }
    char name[96];
    std::snprintf(name, sizeof name, "step (%.2f, %.2f, 0)", step.x, step.y);
    const support::Color c = support::palette(colour++);
    auto& a = plot.add(std::string(name) + ": as generated", t, d0, support::Series::Style::line);
    a.color = c, a.dashed = true;
    plot.add(std::string(name) + ": filtered", t, d1, support::Series::Style::line).color = c;
    auto& o = plot.add(std::string(name) + ": waist offset |Delta|", t, offset, support::Series::Style::line);
    o.color = support::Color{c.r, c.g, c.b, 0.4};
  }
  const double end = plot.series.front().x.back();
  auto& sigma = plot.add("sigma_ZD", {0, end}, {1000 * Margins{}.zd, 1000 * Margins{}.zd}, support::Series::Style::line);
  sigma.color = support::Color{0.5, 0.5, 0.5, 1}, sigma.dashed = true;
  plot.save(path);
}

// The longest straight step kept (x with |theta| = 0 and y nearest the gait's via_y), and the
// toe-to-heel gap it leaves between the feet for an obstacle.
double longest_straight_step(const std::vector<TransitionVerdict>& v, double down, double up) {
  double best = 0;
  for (const TransitionVerdict& t : v)
    if (t.kept && t.down_height == down && t.up_height == up && t.step.yaw == 0) best = std::max(best, t.step.x);
  return best;
}

// f_sigma (§3.1, eq. 3.3) of every kept transition of every height pair: how many are also
// feasible by Ch. 3's margins, and which term fails first when one is not.
struct SigmaSummary {
  std::size_t kept = 0, feasible = 0, by_sc = 0, by_jl = 0, by_zd = 0, by_vz = 0;
  double worst = 1e9, max_zmp_deviation = 0;
};
// f_sigma of each kept transition of `all` (aligned with it; the others left default);
// `filtered`: of the motions after the dynamic filter (dynamic_filter.hpp).
std::vector<Feasibility> feasibility_of_kept(const robot::Robot& robot, const std::vector<TransitionVerdict>& all,
                                             int jobs, bool filtered) {
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].kept) kept.push_back(i);
  std::vector<Feasibility> f(all.size());
  const robot::SelfCollision collision(robot);
  support::parallel_for(kept.size(), jobs, [&](std::size_t k) {
    f[kept[k]] = transition_feasibility(robot, collision, all[kept[k]], {}, filtered);
  });
  return f;
}
// The summary over the kept transitions of `all` (only those of the via heights (via, via) when
// via > 0), with f = feasibility_of_kept(all).
SigmaSummary sigma_of_kept(const std::vector<TransitionVerdict>& all, const std::vector<Feasibility>& f, double via = -1) {
  SigmaSummary s;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (!all[i].kept || (via > 0 && (all[i].down_height != via || all[i].up_height != via))) continue;
    const Feasibility& x = f[i];
    ++s.kept;
    s.worst = std::min(s.worst, x.f_sigma);
    s.max_zmp_deviation = std::max(s.max_zmp_deviation, x.max_zmp_deviation);
    if (x.f_sigma >= 0) {
      ++s.feasible;
      continue;
    }
    // The term that sets f_sigma (the smallest).
    const double m = std::min({x.sc_term, x.jl_term, x.zd_term, x.vz_term});
    if (x.sc_term == m) ++s.by_sc;
    else if (x.jl_term == m) ++s.by_jl;
    else if (x.zd_term == m) ++s.by_zd;
    else ++s.by_vz;
  }
  return s;
}

support::ClaimResult run_transition_model(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const TransitionGrid grid;  // the thesis's grid at both scales: 600 transitions take about a second
  // Every pair of the gait's swing heights; the thesis's count is the one at via_z, both ways.
  const std::vector<TransitionVerdict> all = evaluate_grid(robot, grid, ctx.jobs, ctx.progress, true);
  std::vector<TransitionVerdict> v;
  for (const TransitionVerdict& t : all)
    if (t.down_height == robot.gait.via_z && t.up_height == robot.gait.via_z) v.push_back(t);
  // Before: the waist at its constant height (no drop on long steps).
  const robot::Robot constant = constant_waist(robot);
  const std::vector<TransitionVerdict> before = evaluate_grid(constant, grid, ctx.jobs, false);
  const double via = robot.gait.via_z;
  const Reasons now = reasons(robot, all, via, via), then = reasons(constant, before, via, via);
  support::CsvTable csv({"x_m", "y_m", "theta_deg", "down_height_m", "up_height_m", "waist_drop_m", "reachable",
                         "min_self_distance_m", "min_joint_margin_rad", "min_zmp_margin_m", "kept"});
  for (const TransitionVerdict& t : all)
    csv.add_row({t.step.x, t.step.y, t.step.yaw / kDeg, t.down_height, t.up_height, waist_drop(robot, t.step),
                 static_cast<long long>(t.reachable), t.min_self_distance, t.min_joint_margin, t.min_zmp_margin,
                 static_cast<long long>(t.kept)});
  figure_transition_swing(robot, {0.2, -0.22, 10 * kDeg}, ctx.artifact("transition_swing_height.png"));
  figure_dynamic_filter(robot, ctx.artifact("dynamic_filter.png"));
  csv.write(ctx.artifact("transitions.csv"));
  support::write_file_atomic(ctx.artifact("MODEL.json"), model_json(robot, grid, all).dump(1) + "\n");
  figure_5_2(robot, grid, v, ctx.artifact("fig5_2_transition_model.svg"));

  support::ClaimResult r;
  r.artifacts = {"fig5_2_transition_model.svg", "transition_swing_height.png", "dynamic_filter.png", "transitions.csv",
                 "MODEL.json"};
  const std::size_t kept = now.kept;
  const double rel = (static_cast<double>(kept) - kThesisKept) / kThesisKept;
  char line[256];
  std::snprintf(line, sizeof line, "%zu of %zu grid transitions kept (thesis: %d of 600), %+.0f%%", kept, grid.size(),
                kThesisKept, 100 * rel);
  r.ours = line;
  auto count = [](std::size_t a, std::size_t b) { return std::to_string(a) + " (constant waist: " + std::to_string(b) + ")"; };
  const double stride = longest_straight_step(all, via, via);
  r.comparisons = {{"transitions kept", "276 of 600", std::to_string(kept) + " of " + std::to_string(grid.size())},
                   {"kept with the waist at a constant height (before the drop of long steps)", "276 of 600",
                    std::to_string(then.kept)},
                   {"rejected: IK out of reach", "not stated", count(now.unreachable, then.unreachable)},
                   {"rejected: self-collision", "not stated", count(now.self_collision, then.self_collision)},
                   {"rejected: joint limits", "not stated", count(now.joint_limits, then.joint_limits)},
                   {"rejected: ZMP less than zmp_margin inside the support polygon", "not stated (our criterion)",
                    count(now.zmp_margin, then.zmp_margin)},
                   {"smallest ZMP margin in the support polygon over the kept transitions", "not stated",
                    support::format_measured(now.min_margin_kept * 1000) + " mm"},
                   {"longest straight step kept (theta = 0)", "not stated",
                    support::format_measured(stride) + " m (constant waist: " +
                        support::format_measured(longest_straight_step(before, via, via)) + " m)"}};
  // f_sigma once per kept transition, as generated and filtered; the default via point's are among them.
  const std::vector<Feasibility> f_raw = feasibility_of_kept(robot, all, ctx.jobs, false),
                                 f_filtered = feasibility_of_kept(robot, all, ctx.jobs, true);
  const SigmaSummary sigma = sigma_of_kept(all, f_raw), filtered = sigma_of_kept(all, f_filtered);
  auto sigma_text = [](const SigmaSummary& s) {
    return std::to_string(s.feasible) + " of " + std::to_string(s.kept) + "; the others fail first on self-collision " +
           std::to_string(s.by_sc) + ", joint limits " + std::to_string(s.by_jl) + ", ZMP deviation " +
           std::to_string(s.by_zd) + ", its variance " + std::to_string(s.by_vz) + "; worst f_sigma " +
           support::format_measured(s.worst) + ", largest ZMP deviation " +
           support::format_measured(1000 * s.max_zmp_deviation) + " mm";
  };
  r.comparisons.push_back(
      {"kept transitions (every height pair) with f_sigma >= 0 (§3.1's margins: 2.5 cm, 3 deg, ZMP deviation)", "not stated",
       sigma_text(sigma)});
  r.comparisons.push_back({"the same after the dynamic filter (the waist moved so that the multibody ZMP follows the "
                           "pendulum's; planners/wpg/dynamic_filter.hpp)",
                           "not stated", sigma_text(filtered)});
  const SigmaSummary via_raw = sigma_of_kept(all, f_raw, via), via_filtered = sigma_of_kept(all, f_filtered, via);
  r.comparisons.push_back({"kept transitions at the default via point with f_sigma >= 0, as generated / after the dynamic filter",
                           "not stated",
                           std::to_string(via_raw.feasible) + " / " + std::to_string(via_filtered.feasible) + " of " +
                               std::to_string(via_raw.kept)});
  support::Json per_pair = support::Json::object();
  for (double down : robot.gait.swing_heights)
    for (double up : robot.gait.swing_heights) {
      const Reasons p = reasons(robot, all, down, up);
      char key[64];
      std::snprintf(key, sizeof key, "%g->%g", down, up);
      per_pair[key] = {{"kept", p.kept}, {"unreachable", p.unreachable}, {"self_collision", p.self_collision},
                       {"joint_limits", p.joint_limits}, {"zmp_margin", p.zmp_margin},
                       {"longest_straight_step_m", longest_straight_step(all, down, up)}};
      r.comparisons.push_back({std::string("kept with swing heights ") + key + " m (down, up)", "not stated (§4.2.1: fixed)",
                               std::to_string(p.kept)});
    }
  r.measured = {{"kept", kept}, {"grid", grid.size()}, {"unreachable", now.unreachable},
                {"self_collision", now.self_collision}, {"joint_limits", now.joint_limits},
                {"thesis_kept", kThesisKept}, {"min_zmp_margin_kept_m", now.min_margin_kept},
                {"zmp_margin_rejected", now.zmp_margin}, {"zmp_margin_m", robot.gait.zmp_margin},
                {"constant_waist", {{"kept", then.kept}, {"unreachable", then.unreachable},
                                    {"self_collision", then.self_collision}, {"joint_limits", then.joint_limits},
                                    {"zmp_margin", then.zmp_margin}}},
                {"longest_straight_step_m", stride}, {"swing_height_pairs", per_pair},
                {"f_sigma_of_kept", {{"kept", sigma.kept}, {"feasible", sigma.feasible}, {"self_collision", sigma.by_sc},
                                     {"joint_limits", sigma.by_jl}, {"zmp_deviation", sigma.by_zd},
                                     {"zmp_variance", sigma.by_vz}, {"worst", sigma.worst},
                                     {"max_zmp_deviation_m", sigma.max_zmp_deviation}}},
                {"f_sigma_of_kept_filtered", {{"kept", filtered.kept}, {"feasible", filtered.feasible},
                                              {"self_collision", filtered.by_sc}, {"joint_limits", filtered.by_jl},
                                              {"zmp_deviation", filtered.by_zd}, {"zmp_variance", filtered.by_vz},
                                              {"worst", filtered.worst},
                                              {"max_zmp_deviation_m", filtered.max_zmp_deviation}}},
                {"f_sigma_of_kept_at_via", {{"kept", via_raw.kept}, {"feasible", via_raw.feasible},
                                            {"feasible_filtered", via_filtered.feasible}}},
                {"gait", robot.to_json()["gait"]}, {"relative_difference", rel}, {"grid_spec", grid.to_json()}};
  r.details =
      "Each grid point is a downward then an upward half-step from Q_left, each at rest at both ends, sampled at 5 ms "
      "with the analytic IK (the counts by reason are exclusive: out of reach first, then self-collision, then joint "
      "limits); it is kept when every sample is reachable, within the joint limits, and free of self-collision "
      "between non-adjacent links (FCL on the capsules and boxes of planners/robot/hrp2.yaml). A long step lowers "
      "the waist during its swings, just enough for the leg that reaches furthest to keep its knee bent by "
      "gait.knee_min_deg (§6.7.3's variation of the CoM height; planners/wpg/waist_drop.hpp); the counts with the "
      "waist at a constant height are given beside. Every pair (down, up) of the gait's via-point heights is "
      "evaluated: the via point of the swing that comes down and of the one that rises. The counts depend on the "
      "collision shapes, joint limits and via-point posture, which are assumed (HRP-2's are not in the thesis); we "
      "call the count reproduced when it is within 5% of 276 (a count is exact; a larger gap says that our assumed "
      "robot is not the thesis's; our own target is at least 276). Beyond the thesis's criterion, a kept transition has its ZMP at "
      "least gait.zmp_margin inside the support polygon (the hull of the soles on the ground) at every sample, so "
      "that every transition of the model can be executed as it is.";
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
