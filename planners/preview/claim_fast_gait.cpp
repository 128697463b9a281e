// Claim fast-gait: ten straight strides of 0.35 m (the transition model's longest), executed by
// the preview-control execution generator and by the smoothed half-steps, checked alike.
#include <algorithm>
#include <cstdio>

#include "planners/preview/claims.hpp"
#include "planners/preview/execution.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"

namespace footlab::planners::preview {

namespace {

// Perrin's public implementation of the generator: 2.79 m in 14.34 s with 11 strides of 0.31 m.
constexpr double kPerrinSeconds = 14.34, kPerrinStrides = 11;
constexpr double kPerrinSecondsPerStep = kPerrinSeconds / kPerrinStrides;

wpg::StepsFile straight_walk() {
  wpg::StepsFile f;  // left support first: the right foot lands on the right
  for (int i = 0; i < 10; ++i) f.steps.push_back({0.35, i % 2 == 0 ? -0.19 : 0.19, 0});
  return f;
}

// CoM, ZMP, its reference and the support polygon's extent along one axis against time.
void plot_axis(const robot::Robot& robot, const Execution& w, int axis, const std::filesystem::path& path) {
  support::LinePlot plot;
  const char* name = axis == 0 ? "x" : "y";
  plot.title = std::string("Preview execution, 10 strides of 0.35 m: CoM, ZMP and support polygon (") + name + ")";
  plot.x_label = "t (s)";
  plot.y_label = std::string(name) + " (m)";
  plot.width = 1000;
  std::vector<double> t, com, zmp, ref, lo, hi;
  for (std::size_t k = 0; k < w.samples.size(); ++k) {
    const wpg::State& s = w.samples[k].state;
    const std::vector<Eigen::Vector2d> polygon = wpg::support_polygon(robot, s);
    double a = polygon.front()[axis], b = a;
    for (const Eigen::Vector2d& c : polygon) a = std::min(a, c[axis]), b = std::max(b, c[axis]);
    t.push_back(w.samples[k].t);
    com.push_back(s.com[axis]), zmp.push_back(s.zmp[axis]), ref.push_back(w.zmp_reference[k][axis]);
    lo.push_back(a), hi.push_back(b);
  }
  using S = support::Series::Style;
  const support::Color grey{0.55, 0.55, 0.55, 1};
  plot.add("support polygon, min", t, lo, S::line).color = grey;
  plot.add("support polygon, max", t, hi, S::line).color = grey;
  plot.series.back().dashed = true;
  plot.add("ZMP reference", t, ref, S::line).dashed = true;
  plot.add("ZMP (cart-table)", t, zmp, S::line);
  plot.add("CoM", t, com, S::line);
  // Room above the data for the legend.
  const double top = *std::max_element(hi.begin(), hi.end()), bottom = *std::min_element(lo.begin(), lo.end());
  plot.y_range = std::array<double, 2>{bottom - 0.05, top + 0.3 * (top - bottom)};
  plot.save(path);
}

// The CoM's forward position against time for both generators on the same steps.
void plot_progress(const std::vector<wpg::Sample>& preview, const std::vector<wpg::Sample>& half_steps,
                   const std::filesystem::path& path) {
  support::LinePlot plot;
  plot.title = "10 strides of 0.35 m: CoM forward position, preview execution vs smoothed half-steps";
  plot.width = 960;
  plot.x_label = "t (s)";
  plot.y_label = "CoM x (m)";
  int i = 0;
  for (auto [s, name] : {std::pair{&preview, "preview execution"}, {&half_steps, "half-steps, smoothed (§4.2.2)"}}) {
    std::vector<double> t, x;
    for (const wpg::Sample& u : *s) t.push_back(u.t), x.push_back(u.state.com.x());
    plot.add(name, t, x, support::Series::Style::line).color = support::palette(i++);
  }
  plot.save(path);
}

support::Json row(const robot::Robot& robot, const wpg::MotionReport& m, double duration, std::size_t steps) {
  support::Json j = m.to_json(robot);
  j["duration_s"] = duration;
  j["seconds_per_step"] = duration / static_cast<double>(steps);
  return j;
}

support::ClaimResult run_fast_gait(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const robot::SelfCollision collision(robot);
  const wpg::StepsFile steps = straight_walk();
  const std::size_t n = steps.steps.size();

  const ExecutionGenerator generator(robot);
  const Execution fast = generator.generate(steps);
  const wpg::MotionReport fast_checks = wpg::check_motion(robot, collision, fast.samples, steps.first_support, steps.steps);

  wpg::Sequence seq = wpg::make_walk(robot, steps.first_support, steps.steps);
  wpg::SmoothingOptions options;
  options.max_evaluations = ctx.quick() ? 10 : 20;
  wpg::smooth(robot, seq, wpg::kinematic_check(robot, collision), options);
  const std::vector<wpg::Sample> half = wpg::sample(robot, seq, robot.gait.sample_dt);
  const wpg::MotionReport half_checks = wpg::check_motion(robot, collision, half, steps.first_support, steps.steps);

  plot_axis(robot, fast, 1, ctx.artifact("fast_gait_lateral.png"));
  plot_axis(robot, fast, 0, ctx.artifact("fast_gait_forward.png"));
  plot_progress(fast.samples, half, ctx.artifact("fast_gait_progress.png"));
  support::CsvTable csv({"generator", "duration_s", "seconds_per_step", "central_zmp_error_m", "min_support_margin_m",
                         "slide_violations", "landings_ok", "min_joint_margin_rad", "min_self_distance_m",
                         "max_foot_speed_mps", "all_checks_pass"});
  for (auto [name, m, d] : {std::tuple{"preview", &fast_checks, fast.duration}, {"halfstep_smoothed", &half_checks, seq.duration()}})
    csv.add_row({std::string(name), d, d / static_cast<double>(n), m->zmp.max_error, m->min_support_margin,
                 static_cast<long long>(m->slide.violations), std::string(m->landing.ok() ? "yes" : "no"),
                 m->kinematics.min_joint_margin, m->kinematics.min_self_distance, m->max_foot_speed,
                 std::string(m->passes(robot) ? "yes" : "no")});
  csv.write(ctx.artifact("fast_gait.csv"));

  const double ours = fast.seconds_per_step(n), half_per_step = seq.duration() / static_cast<double>(n);
  support::ClaimResult r;
  r.artifacts = {"fast_gait_lateral.png", "fast_gait_forward.png", "fast_gait_progress.png", "fast_gait.csv"};
  char line[320], a[64], b[64], c[96], d[96];
  std::snprintf(line, sizeof line,
                "10 strides of 0.35 m: preview execution %.2f s (%.3f s a step, checks %s), smoothed half-steps %.2f s "
                "(%.3f s a step)",
                fast.duration, ours, fast_checks.passes(robot) ? "pass" : "FAIL", seq.duration(), half_per_step);
  r.ours = line;
  std::snprintf(a, sizeof a, "%.3f s", ours);
  std::snprintf(b, sizeof b, "%.3f s", half_per_step);
  std::snprintf(c, sizeof c, "%.2e m (<= 2e-4), %.1f mm (>= %.0f mm)", fast_checks.zmp.max_error,
                1e3 * fast_checks.min_support_margin, 1e3 * robot.gait.zmp_margin);
  std::snprintf(d, sizeof d, "%.3f rad, %.1f mm, %.2f m/s (<= %.1f)", fast_checks.kinematics.min_joint_margin,
                1e3 * fast_checks.kinematics.min_self_distance, fast_checks.max_foot_speed, robot.gait.max_swing_speed);
  char perrin[96];
  std::snprintf(perrin, sizeof perrin, "%.2f s (%.2f s for %.0f strides of 0.31 m)", kPerrinSecondsPerStep, kPerrinSeconds,
                kPerrinStrides);
  r.comparisons = {{"seconds a step, preview execution (0.35 m strides)", perrin, a},
                   {"seconds a step, smoothed half-steps (same steps)", perrin, b},
                   {"central-difference ZMP error, ZMP margin in the support polygon", "not stated", c},
                   {"joint-limit margin, self-distance, fastest foot", "not stated", d}};
  r.measured = {{"preview", row(robot, fast_checks, fast.duration, n)},
                {"halfstep_smoothed", row(robot, half_checks, seq.duration(), n)},
                {"perrin_seconds_per_step", kPerrinSecondsPerStep},
                {"waist_drop_m", fast.waist_drop},
                {"timing",
                 {{"single_support_s", generator.parameters().timing.single_support},
                  {"double_support_s", generator.parameters().timing.double_support},
                  {"first_descent_s", generator.parameters().timing.first_descent},
                  {"final_rise_s", generator.parameters().timing.final_rise},
                  {"settle_s", generator.parameters().timing.settle}}},
                {"weights", {{"Qe", generator.parameters().weights.Qe}, {"R", generator.parameters().weights.R},
                             {"horizon_s", generator.parameters().weights.horizon}}}};
  r.details =
      "Ten straight strides of 0.35 m (the transition model's longest straight step, the feet 0.19 m apart), from "
      "and back to the via-point posture of the half-step walk. The preview execution (planners/preview/execution.hpp): "
      "the ZMP reference of the steps (on the support sole's centre in single support, a C^2 shift between the "
      "soles' centres in 0.2 s of double support) tracked by the cart-table preview controller, the CoM moving "
      "through every phase; swings of 1.0 s (long enough for the foot to stay under max_swing_speed) that lift "
      "vertically to h_clear before moving and land vertically; the CoM brought exactly to rest over the last 0.6 s. "
      "The half-steps: the same steps, at rest at both ends of every half-step, smoothed by the overlaps of §4.2.2. "
      "Both are checked alike on their 5 ms samples: the ZMP recomputed by central differences in the general form "
      "within 2e-4 m, the ZMP at least 1 cm inside the support polygon, no horizontal motion of a foot below "
      "h_clear, the feet landing where the steps compose, IK within the joint limits and free of self-collision, "
      "the feet under max_swing_speed, the CoM at rest at both ends. The number compared: the walk's duration "
      "divided by its strides, as 14.34 s / 11 for Perrin's implementation. Reproduced when the preview execution "
      "takes at most 1.30 s a step and passes every check.";
  const bool ok = fast_checks.passes(robot) && ours <= kPerrinSecondsPerStep + 1e-9;
  if (ok) {
    r.verdict = support::Verdict::reproduced;
  } else {
    r.verdict = support::Verdict::deviates;
    r.reason = !fast_checks.passes(robot) ? "the preview execution fails a check (fast_gait.csv)"
                                          : std::string("the preview execution takes ") + a + " a step, more than 1.30 s";
  }
  return r;
}

}  // namespace

std::vector<support::Claim> claims() {
  return {{"fast-gait", "§4.2 (the generator's public implementation)", "Walking as fast as Perrin's generator",
           "Perrin's public implementation of the half-step generator walks 2.79 m in 14.34 s with 11 strides of 0.31 m "
           "(1.30 s a step)",
           run_fast_gait}};
}

}  // namespace footlab::planners::preview
