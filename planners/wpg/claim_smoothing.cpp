// Claim smoothing-speedup: a raw 10-step sequence and its smoothed version (§4.2.2, Fig. 4.5),
// with figures like Figs. 4.2, 4.4 and 4.5.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/robot/body.hpp"
#include "planners/wpg/claims.hpp"
#include "planners/wpg/gait_cost.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"

namespace footlab::planners::wpg {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// Ten transitions from Q_left: a forward walk that turns left, then right, in the frame of
// each support foot (y away from the support foot).
std::vector<Placement> ten_steps() {
  const double x[10] = {0.15, 0.20, 0.25, 0.25, 0.20, 0.20, 0.25, 0.20, 0.15, 0.10};
  const double yaw[10] = {0, 0, 10, 10, 10, 0, -10, -10, 0, 0};
  std::vector<Placement> s;
  for (int i = 0; i < 10; ++i) {
    const double sign = i % 2 == 0 ? -1.0 : 1.0;  // left support first: the right foot lands on the right
    s.push_back({x[i], sign * 0.19, yaw[i] * kDeg});
  }
  return s;
}

std::vector<double> times(double duration, double dt) {
  std::vector<double> t;
  for (double s = 0; s <= duration + 1e-12; s += dt) t.push_back(s);
  return t;
}

// Fig. 4.2: the ZMP of one upward half-step and CoM candidates for several y'(0).
void figure_4_2(const robot::Robot& robot, const std::filesystem::path& path) {
  // The thesis's form: a family of C^2 solutions indexed by y'(0) (at rest there is one, y'(0) = 0).
  const HalfStep h(robot, HalfStepKind::upward, Side::left, {0, 0, 0}, {0.1, -0.2, 0}, BoundarySolve::closed_form);
  const Pendulum p{robot.gait.z_c, robot.gait.g};
  const double v = h.com_y().initial_velocity();
  support::LinePlot plot;
  plot.title = "Upward half-step, thesis's form: p_y(t) and C^2 solutions y(t) (cf. Fig. 4.2)";
  plot.x_label = "t (s)";
  plot.y_label = "y (m)";
  const std::vector<double> t = times(h.duration(), 0.01);
  std::vector<double> zmp;
  for (double s : t) zmp.push_back(h.com_y().zmp(s).v);
  plot.add("ZMP p_y", t, zmp, support::Series::Style::line).color = support::Color{0, 0, 0, 1};
  for (double dv : {-0.06, -0.03, 0.0, 0.03, 0.06}) {
    const ComAxis c(p, h.com_y().zmp_shift(), h.duration(), v + dv);
    std::vector<double> y;
    for (double s : t) y.push_back(c.com(s).v);
    char name[64];
    std::snprintf(name, sizeof name, dv == 0 ? "y(T) = 0: y'(0) = %.4f" : "y'(0) = %.4f", v + dv);
    auto& series = plot.add(name, t, y, support::Series::Style::line);
    series.dashed = dv != 0;
  }
  plot.y_range = std::array<double, 2>{-0.2, 0.1};
  plot.save(path);
}

// Fig. 4.4: an upward then a downward half-step with increasing overlap.
void figure_4_4(const robot::Robot& robot, const std::filesystem::path& path, double bound) {
  const HalfStep up(robot, HalfStepKind::upward, Side::left, {0, 0, 0}, {-0.2, -0.19, 0});
  const HalfStep down(robot, HalfStepKind::downward, Side::left, {0, 0, 0}, {0.2, -0.19, 0});
  support::LinePlot plot;
  plot.title = "Upward then downward half-step, overlap D (cf. Fig. 4.4)";
  plot.x_label = "t (s)";
  plot.y_label = "y (m)";
  int i = 0;
  for (double d : {0.0, bound / 3, 2 * bound / 3, bound}) {
    Sequence seq({up, down});
    seq.set_overlap(0, d);
    std::vector<double> t = times(seq.duration(), 0.01), y, p;
    for (double s : t) {
      const State st = seq.at(s);
      y.push_back(st.com.y());
      p.push_back(st.zmp.y());
    }
    char name[64];
    std::snprintf(name, sizeof name, "CoM y, D = %.2f s", d);
    plot.add(name, t, y, support::Series::Style::line).color = support::palette(i);
    std::snprintf(name, sizeof name, "ZMP p_y, D = %.2f s", d);
    auto& zs = plot.add(name, t, p, support::Series::Style::line);
    zs.color = support::palette(i);
    zs.dashed = true;
    ++i;
  }
  plot.save(path);
}

void add_path(support::Scene& scene, const Sequence& seq, bool zmp, support::Style style) {
  std::vector<support::Point2> pts;
  for (double s : times(seq.duration(), 0.01)) {
    const State st = seq.at(s);
    const Eigen::Vector2d& v = zmp ? st.zmp : st.com;
    pts.push_back({v.x(), v.y()});
  }
  scene.polyline(pts, style);
}

void add_footprints(support::Scene& scene, const robot::Robot& robot, const Sequence& seq) {
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const Placement& f = seq.half_step(k).support_pose();
    const double c = std::cos(f.yaw), s = std::sin(f.yaw), L = robot.legs.foot_length / 2, W = robot.legs.foot_width / 2;
    std::vector<support::Point2> corners;
    for (auto [u, v] : {std::pair{L, W}, {-L, W}, {-L, -W}, {L, -W}})
      corners.push_back({f.x + c * u - s * v, f.y + s * u + c * v});
    support::Style st;
    st.stroke = support::Color{0.4, 0.4, 0.4, 1};
    st.fill = support::Color{0.85, 0.85, 0.85, 0.5};
    scene.polygon(corners, st);
  }
}

// Fig. 4.5: CoM and ZMP support paths of the raw and of the smoothed sequence.
void figure_4_5(const robot::Robot& robot, const Sequence& raw, const Sequence& smooth,
                const std::filesystem::path& path) {
  support::Scene scene;
  add_footprints(scene, robot, raw);
  support::Style zmp_style, raw_style, smooth_style;
  zmp_style.stroke = support::Color{0, 0, 0, 1};
  zmp_style.line_width = 1.5;
  raw_style.stroke = support::palette(0);
  raw_style.dashed = true;
  raw_style.line_width = 1.5;
  smooth_style.stroke = support::palette(1);
  smooth_style.line_width = 2;
  add_path(scene, raw, true, zmp_style);
  add_path(scene, raw, false, raw_style);
  add_path(scene, smooth, false, smooth_style);
  scene.set_title("ZMP (black), CoM raw (dashed) and smoothed (solid) in the plane (cf. Fig. 4.5)");
  scene.save(path, 900);
}

void figure_against_time(const Sequence& raw, const Sequence& smooth, const std::filesystem::path& path) {
  support::LinePlot plot;
  plot.title = "CoM and ZMP lateral position against time: raw vs smoothed";
  plot.x_label = "t (s)";
  plot.y_label = "y (m)";
  int i = 0;
  for (const Sequence* s : {&raw, &smooth}) {
    std::vector<double> t = times(s->duration(), 0.01), y, p;
    for (double u : t) {
      const State st = s->at(u);
      y.push_back(st.com.y());
      p.push_back(st.zmp.y());
    }
    const std::string which = i == 0 ? "raw" : "smoothed";
    plot.add("CoM y, " + which, t, y, support::Series::Style::line).color = support::palette(i);
    auto& z = plot.add("ZMP p_y, " + which, t, p, support::Series::Style::line);
    z.color = support::palette(i);
    z.dashed = true;
    ++i;
  }
  plot.save(path);
}


// The swing foot's height against time, and its side view (height against the distance it has
// travelled horizontally), for the raw and the smoothed sequence (cf. Fig. 5.7).
struct SwingTrace {
  std::vector<double> t, z, travelled;
};
SwingTrace swing_trace(const Sequence& seq, Side foot, double t_begin, double t_end) {
  SwingTrace tr;
  const int f = static_cast<int>(foot);
  Eigen::Vector2d last = seq.at(t_begin).foot[f].head<2>();
  double d = 0;
  for (double u : times(t_end - t_begin, 0.005)) {
    const State st = seq.at(t_begin + u);
    d += (st.foot[f].head<2>() - last).norm();
    last = st.foot[f].head<2>();
    tr.t.push_back(t_begin + u);
    tr.z.push_back(st.foot[f][2]);
    tr.travelled.push_back(d);
  }
  return tr;
}

void figure_5_7(const robot::Robot& robot, const Sequence& raw, const Sequence& smoothed, Side foot,
                const std::string& what, const std::filesystem::path& height, const std::filesystem::path& side_view) {
  support::LinePlot h, v;
  h.title = "Swing foot height against time, " + what + " (cf. Fig. 5.7)";
  h.x_label = "t (s)";
  h.y_label = "swing foot height (m)";
  v.title = "Swing foot side view, " + what + ": height against horizontal distance travelled";
  v.x_label = "horizontal distance travelled (m)";
  v.y_label = "height (m)";
  int i = 0;
  for (const Sequence* s : {&raw, &smoothed}) {
    const SwingTrace tr = swing_trace(*s, foot, 0, s->duration());
    const std::string name = i == 0 ? "raw" : "smoothed";
    auto& a = h.add(name, tr.t, tr.z, support::Series::Style::line);
    a.color = support::palette(i);
    a.dashed = i == 0;
    auto& b = v.add(name, tr.travelled, tr.z, support::Series::Style::line);
    b.color = support::palette(i);
    b.dashed = i == 0;
    ++i;
  }
  for (support::LinePlot* p : {&h, &v}) {
    const auto x = p->series[0].x.back();
    p->add("h_clear", {0, std::max(x, p->series[1].x.back())}, {robot.gait.h_clear, robot.gait.h_clear},
           support::Series::Style::line)
        .color = support::Color{0.5, 0.5, 0.5, 1};
    p->series.back().dashed = true;
  }
  h.save(height);
  v.save(side_view);
}

// The CoM's lateral velocity across the first junctions of a walk: the thesis's form jumps
// there (x'(0), x'(T) neglected), the at-rest half-steps do not.
void figure_com_velocity(const robot::Robot& robot, const std::vector<Placement>& steps, const Sequence& smoothed,
                         const std::filesystem::path& path) {
  // Before: the thesis's form with the timing used until now (T = 1.0 s, t1 = 0.35 s).
  const robot::Robot before_robot = with_timing(robot, 1.0, 0.35);
  const Sequence before = make_walk(before_robot, Side::left, steps, BoundarySolve::closed_form);
  const Sequence thesis = make_walk(robot, Side::left, steps, BoundarySolve::closed_form);
  const Sequence rest = make_walk(robot, Side::left, steps);
  support::LinePlot plot;
  plot.title = "CoM lateral velocity, 5 ms samples (grey: the junctions of \"before\")";
  plot.x_label = "t (s)";
  plot.y_label = "dy/dt (m/s)";
  const double end = 3 * robot.gait.T;
  int i = 0;
  for (auto [seq, name] : {std::pair{&before, "before: thesis's form, T = 1.0 s, t1 = 0.35 s, raw"},
                           {&thesis, "thesis's form, T = 2.4 s, t1 = 0.6 s, raw"}, {&rest, "at rest, raw"},
                           {&smoothed, "at rest, smoothed"}}) {
    std::vector<double> t, v;
    for (double u : times(std::min(end, seq->duration()), 0.005)) {
      t.push_back(u);
      v.push_back(seq->at(u).com_velocity.y());
    }
    plot.add(name, t, v, support::Series::Style::line).color = support::palette(i++);
  }
  for (double b : {1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0}) {  // the junctions of "before"
    plot.add("", {b, b}, {-0.3, 0.3}, support::Series::Style::line).color = support::Color{0.7, 0.7, 0.7, 1};
    plot.series.back().dashed = true;
  }
  plot.y_range = std::array<double, 2>{-0.4, 0.6};  // room for the legend
  plot.save(path);
}

void write_gait_costs(const std::vector<GaitCost>& costs, const std::filesystem::path& path) {
  support::CsvTable csv({"T_s", "t1_s", "t2_s", "shift_s", "shift_over_time_constant", "min_shift_gap_s",
                         "raw_duration_s", "smoothed_duration_s", "speedup", "kept", "grid", "min_zmp_margin_walk_m",
                         "min_zmp_margin_kept_m", "kept_below_zmp_margin", "thesis_form_boundary_velocity_mps"});
  const robot::GaitParameters& G = robot::default_robot().gait;
  for (const GaitCost& c : costs)
    csv.add_row({c.T, c.t1, c.T - c.t1, c.T - 2 * c.t1, (c.T - 2 * c.t1) * G.omega(), c.min_shift_gap, c.raw_duration,
                 c.smoothed_duration, c.speedup(), static_cast<long long>(c.kept), static_cast<long long>(c.grid),
                 c.min_zmp_margin_walk, c.min_zmp_margin_kept, static_cast<long long>(c.kept_below_margin),
                 c.thesis_boundary_velocity});
  csv.write(path);
}

support::ClaimResult run_smoothing(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const robot::SelfCollision collision(robot);
  const Sequence raw = make_walk(robot, Side::left, ten_steps());
  const TrajectoryCheck kinematics = kinematic_check(robot, collision);

  Sequence ours = raw;
  SmoothingOptions with_contact;
  with_contact.max_evaluations = ctx.quick() ? 10 : 20;
  const SmoothingResult a = smooth(robot, ours, kinematics, with_contact);
  Sequence literal = raw;
  SmoothingOptions thesis_bounds = with_contact;
  thesis_bounds.require_ground_contact = false;
  const SmoothingResult b = smooth(robot, literal, kinematics, thesis_bounds);

  const double ratio = a.raw_duration / a.smoothed_duration, ratio_literal = b.raw_duration / b.smoothed_duration;
  support::CsvTable csv({"pair", "kind", "bound_s", "overlap_s", "evaluations", "overlap_thesis_bounds_s"});
  for (std::size_t k = 0; k < a.searches.size(); ++k) {
    const bool up_down = raw.half_step(k).kind() == HalfStepKind::upward;
    csv.add_row({static_cast<long long>(k), std::string(up_down ? "upward->downward" : "downward->upward"),
                 a.searches[k].delta_max, a.searches[k].delta, static_cast<long long>(a.searches[k].evaluations),
                 b.searches[k].delta});
  }
  csv.write(ctx.artifact("overlaps.csv"));

  double ud_bound = 0;
  for (std::size_t k = 0; k < a.searches.size(); ++k)
    if (raw.half_step(k).kind() == HalfStepKind::upward) ud_bound = std::max(ud_bound, a.searches[k].delta_max);
  figure_4_2(robot, ctx.artifact("fig4_2_com_candidates.svg"));
  figure_4_4(robot, ctx.artifact("fig4_4_overlap.svg"), overlap_bound(robot, Sequence({
      HalfStep(robot, HalfStepKind::upward, Side::left, {0, 0, 0}, {-0.2, -0.19, 0}),
      HalfStep(robot, HalfStepKind::downward, Side::left, {0, 0, 0}, {0.2, -0.19, 0})}), 0));
  figure_4_5(robot, raw, ours, ctx.artifact("fig4_5_paths.svg"));
  figure_4_5(robot, raw, ours, ctx.artifact("fig4_5_paths.png"));
  figure_against_time(raw, ours, ctx.artifact("com_zmp_time.svg"));
  // Fig. 5.7: one full step (upward then downward half-step on the left foot) raw and smoothed,
  // and the right foot along the ten-step walk.
  const Sequence step_raw({HalfStep(robot, HalfStepKind::upward, Side::left, {0, 0, 0}, {-0.2, -0.19, 0}),
                           HalfStep(robot, HalfStepKind::downward, Side::left, {0, 0, 0}, {0.2, -0.19, 0})});
  Sequence step_smoothed = step_raw;
  smooth(robot, step_smoothed, kinematics, with_contact);
  figure_5_7(robot, step_raw, step_smoothed, Side::right, "one step", ctx.artifact("fig5_7_swing_height.png"),
             ctx.artifact("fig5_7_swing_side_view.png"));
  figure_5_7(robot, raw, ours, Side::right, "right foot of the 10-step walk", ctx.artifact("swing_height_walk.png"),
             ctx.artifact("swing_side_view_walk.png"));
  figure_com_velocity(robot, ten_steps(), ours, ctx.artifact("com_velocity_junctions.png"));

  // The cost of the gait's timing (hrp2.yaml, docs/wpg.md).
  std::vector<std::pair<double, double>> timings = {{1.6, 0.4}, {2.4, 0.6}};
  if (!ctx.quick()) timings = {{1.2, 0.3}, {1.6, 0.4}, {2.0, 0.5}, {2.0, 0.6}, {2.4, 0.6}, {2.4, 0.8}, {2.8, 0.7}};
  std::vector<GaitCost> costs;
  for (auto [T, t1] : timings) costs.push_back(measure_gait_cost(with_timing(robot, T, t1), Side::left, ten_steps(), ctx.jobs));
  write_gait_costs(costs, ctx.artifact("gait_cost.csv"));
  support::Json gait_costs = support::Json::array();
  for (const GaitCost& c : costs)
    gait_costs.push_back({{"T", c.T}, {"t1", c.t1}, {"raw_s", c.raw_duration}, {"smoothed_s", c.smoothed_duration},
                          {"speedup", c.speedup()}, {"kept", c.kept}, {"min_zmp_margin_kept_m", c.min_zmp_margin_kept},
                          {"kept_below_zmp_margin", c.kept_below_margin},
                          {"thesis_form_boundary_velocity_mps", c.thesis_boundary_velocity}});

  support::ClaimResult r;
  r.artifacts = {"fig5_7_swing_height.png", "fig5_7_swing_side_view.png", "swing_height_walk.png", "swing_side_view_walk.png",
                 "com_velocity_junctions.png", "fig4_5_paths.png", "fig4_5_paths.svg", "com_zmp_time.svg", "fig4_4_overlap.svg",
                 "fig4_2_com_candidates.svg", "overlaps.csv", "gait_cost.csv"};
  char line[256];
  std::snprintf(line, sizeof line, "10 steps: raw %.2f s, smoothed %.2f s, %.2fx faster (%.2fx with the thesis's bounds alone)",
                a.raw_duration, a.smoothed_duration, ratio, ratio_literal);
  r.ours = line;
  char q[64], q2[64], d1[64], d2[64];
  std::snprintf(q, sizeof q, "%.2fx", ratio);
  std::snprintf(q2, sizeof q2, "%.2fx", ratio_literal);
  std::snprintf(d1, sizeof d1, "%.2f s -> %.2f s", a.raw_duration, a.smoothed_duration);
  std::snprintf(d2, sizeof d2, "%.2f s -> %.2f s", b.raw_duration, b.smoothed_duration);
  r.comparisons = {{"speed-up of the smoothed sequence", "about 3x (§4.2.2, Fig. 4.5)", q},
                   {"durations (raw -> smoothed), one foot always on the ground", "not stated", d1},
                   {"speed-up with the bounds of §4.2.2 alone (D <= T down->up)", "about 3x", q2},
                   {"durations with the bounds of §4.2.2 alone", "not stated", d2}};
  support::Json overlaps = support::Json::array(), overlaps_literal = support::Json::array();
  for (std::size_t k = 0; k < a.searches.size(); ++k) {
    overlaps.push_back(a.searches[k].delta);
    overlaps_literal.push_back(b.searches[k].delta);
  }
  r.measured = {{"raw_duration_s", a.raw_duration}, {"smoothed_duration_s", a.smoothed_duration}, {"ratio", ratio},
                {"ratio_thesis_bounds", ratio_literal}, {"smoothed_duration_thesis_bounds_s", b.smoothed_duration},
                {"overlaps_s", overlaps}, {"overlaps_thesis_bounds_s", overlaps_literal},
                {"max_upward_downward_bound_s", ud_bound}, {"gait", robot.to_json()["gait"]}, {"gait_costs", gait_costs}};
  r.details =
      "Ten transitions from Q_left (forward steps of 0.10-0.25 m, lateral 0.19 m, turning by 10 deg), every half-step "
      "at rest at both ends, each overlap set left to right by the anytime dichotomy of §4.2.2 under: the ZMP at "
      "least zmp_margin inside the support polygon; for upward->downward pairs (the bound of §4.2.2) the two ZMP "
      "shifts at least min_zmp_shift_gap apart (Fig. 5.7), the swing foot above the ground, no faster than "
      "max_swing_speed (or the raw pair's own peak) and moving horizontally only at least h_clear high; IK "
      "reachable, no joint-limit violation and no self-collision (FCL). The first row also requires one foot on the "
      "ground at all times; since the swing foot now moves only in single support ([t2, T] upward, [0, t1] "
      "downward), the bound D <= T of §4.2.2 for downward->upward pairs already implies it and both rows agree. "
      "The verdict: about 3x means within [2.5x, 3.5x]. The half-step timing (T, t1), the swing and ZMP limits are "
      "assumed values (planners/robot/hrp2.yaml); the thesis does not give its own. gait_cost.csv measures other "
      "timings: raw and smoothed durations of this walk, transitions kept on the grid of §5.1.1, the ZMP's margin, "
      "and the boundary velocities of the thesis's form. Figures: the swing foot's height against time and its "
      "side view, raw and smoothed (cf. Fig. 5.7), and the CoM velocity across the junctions.";
  // The verdict follows the method as the thesis states it (D <= T down->up); the row with one
  // foot always on the ground is shown beside it (docs/wpg.md).
  if (ratio_literal >= 2.5 && ratio_literal <= 3.5) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = std::string("speed-up ") + q2 + " with the bounds of §4.2.2 (" + q +
               " with one foot always on the ground), outside [2.5x, 3.5x]; the ratio depends on T, t1, the ZMP and "
               "swing limits, which the thesis does not give (gait_cost.csv)";
  }
  return r;
}

}  // namespace

support::Claim smoothing_speedup_claim() {
  return {"smoothing-speedup", "§4.2.2, Figs. 4.4-4.5", "Smoothing makes walking about 3x faster",
          "After the smoothing the CoM trajectory is visually smoother and the new trajectory is much faster "
          "(about 3 times faster)",
          run_smoothing};
}

}  // namespace footlab::planners::wpg
