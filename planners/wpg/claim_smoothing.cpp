// Claim smoothing-speedup: a raw 10-step sequence and its smoothed version (§4.2.2, Fig. 4.5),
// with figures like Figs. 4.2, 4.4 and 4.5.
#include <cmath>
#include <cstdio>
#include <numbers>

#include "planners/robot/body.hpp"
#include "planners/wpg/claims.hpp"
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
  const HalfStep h(robot, HalfStepKind::upward, Side::left, {0, 0, 0}, {0.1, -0.2, 0});
  const Pendulum p{robot.gait.z_c, robot.gait.g};
  const double v = h.com_y().initial_velocity();
  support::LinePlot plot;
  plot.title = "Upward half-step: p_y(t) and C^2 solutions y(t) (cf. Fig. 4.2)";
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
  figure_against_time(raw, ours, ctx.artifact("com_zmp_time.svg"));

  support::ClaimResult r;
  r.artifacts = {"fig4_5_paths.svg", "com_zmp_time.svg", "fig4_4_overlap.svg", "fig4_2_com_candidates.svg", "overlaps.csv"};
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
                {"max_upward_downward_bound_s", ud_bound}, {"gait", robot.to_json()["gait"]}};
  r.details =
      "Ten transitions from Q_left (forward steps of 0.10-0.25 m, lateral 0.19 m, turning by 10 deg), each overlap "
      "set left to right by the anytime dichotomy of §4.2.2 under: swing foot above the ground and slower than "
      "max_swing_speed (the upward->downward bound), IK reachable, no joint-limit violation and no self-collision "
      "(FCL). The first row also requires one foot on the ground at all times, which caps downward->upward "
      "overlaps at 2 t1 (for larger D the lifting foot leaves before the other has landed); the second row uses "
      "the bound D <= T of §4.2.2 as stated, and decides the verdict (about 3x means within [2.5x, 3.5x]). The half-step timing (T, t1) and the swing limits are assumed values "
      "(planners/robot/hrp2.yaml); the thesis does not give its own.";
  // The verdict follows the method as the thesis states it (D <= T down->up); the row with one
  // foot always on the ground is shown beside it (docs/wpg.md).
  if (ratio_literal >= 2.5 && ratio_literal <= 3.5) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = std::string("speed-up ") + q2 + " with the bounds of §4.2.2 (" + q +
               " with one foot always on the ground), outside [2.5x, 3.5x]; the ratio depends on T, t1 and the "
               "swing limits, which the thesis does not give";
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
