// Claim eq-4.23: the overlap operators keep the linear inverted pendulum exact - across every
// junction, now that every half-step starts and ends with the CoM at rest - and the walks they
// give lift their feet and land them where the steps say.
#include <cmath>
#include <cstdio>

#include "planners/robot/body.hpp"
#include "planners/robot/robot_model.hpp"
#include "planners/wpg/claims.hpp"
#include "planners/wpg/motion_checks.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/zmp_check.hpp"
#include "support/csv.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::planners::wpg {

namespace {

std::vector<Eigen::Vector3d> as_vectors(const std::vector<Placement>& steps) {
  std::vector<Eigen::Vector3d> v;
  for (const Placement& p : steps) v.emplace_back(p.x, p.y, p.yaw);
  return v;
}

double max_boundary_velocity(const Sequence& seq) {
  double v = 0;
  for (std::size_t k = 0; k < seq.size(); ++k) {
    const HalfStep& h = seq.half_step(k);
    for (const ComAxis* c : {&h.com_x(), &h.com_y()})
      v = std::max({v, std::abs(c->initial_velocity()), std::abs(c->final_velocity())});
  }
  return v;
}

support::ClaimResult run_zmp_identity(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const robot::Robot constant = constant_waist(robot);  // (4.23)'s premise for any overlap
  const robot::SelfCollision collision(robot);
  const Pendulum pendulum{robot.gait.z_c, robot.gait.g};
  const std::size_t count = ctx.quick() ? 24 : 400;
  const double dt = robot.gait.sample_dt;
  struct Row {
    int transitions = 0;
    double raw_duration = 0, smoothed_duration = 0;
    double analytic = 0;                          // |p - Z(x)|, x'' analytic, random overlaps
    double fd_raw = 0, fd_random = 0, fd_smoothed = 0;  // central differences at 5 ms
    SlideCheck slide_raw, slide_smoothed;
    bool land_raw = false, land_smoothed = false;
    double thesis_boundary_velocity = 0, thesis_fd = 0, thesis_jump = 0;  // the thesis's form, raw
  };
  std::vector<Row> rows(count);
  support::Progress bar("eq-4.23", count, ctx.progress);
  support::parallel_for(count, ctx.jobs, [&](std::size_t i) {
    support::Rng rng(support::derive_seed(ctx.seed, i));
    const Side first = rng.coin(0.5) ? Side::left : Side::right;
    Row& r = rows[i];
    r.transitions = static_cast<int>(rng.between(1, 5));
    const std::vector<Placement> steps = random_steps(rng, first, r.transitions);
    const std::vector<double> heights = random_swing_heights(rng, robot, r.transitions);
    const Sequence raw = make_walk(robot, first, steps, BoundarySolve::at_rest, heights);
    Sequence random = make_walk(constant, first, steps, BoundarySolve::at_rest, heights), smoothed = raw;
    randomise_overlaps(rng, random);
    smooth(robot, smoothed, kinematic_check(robot, collision));
    r.raw_duration = raw.duration();
    r.smoothed_duration = smoothed.duration();
    r.analytic = check_zmp_identity(random, pendulum, dt, false).max_analytic_error;
    const std::vector<Sample> s_raw = sample(robot, raw, dt), s_smooth = sample(robot, smoothed, dt);
    r.fd_raw = central_zmp_check(robot, s_raw).max_error;
    r.fd_random = central_zmp_check(constant, sample(constant, random, dt)).max_error;
    r.fd_smoothed = central_zmp_check(robot, s_smooth).max_error;
    r.slide_raw = slide_check(robot, s_raw);
    r.slide_smoothed = slide_check(robot, s_smooth);
    r.land_raw = landing_check(s_raw, first, as_vectors(steps)).ok();
    r.land_smoothed = landing_check(s_smooth, first, as_vectors(steps)).ok();
    const Sequence thesis = make_walk(robot, first, steps, BoundarySolve::closed_form);
    r.thesis_boundary_velocity = max_boundary_velocity(thesis);
    r.thesis_fd = central_zmp_check(robot, sample(robot, thesis, dt)).max_error;
    r.thesis_jump = check_zmp_identity(thesis, pendulum, dt, false).max_velocity_jump;
    bar.advance();
  });
  bar.finish();

  support::CsvTable csv({"sequence", "transitions", "raw_duration_s", "smoothed_duration_s", "max_analytic_error_m",
                         "central_fd_error_raw_m", "central_fd_error_random_overlaps_m", "central_fd_error_smoothed_m",
                         "low_motion_raw_m", "low_motion_smoothed_m", "landings_raw_ok", "landings_smoothed_ok",
                         "thesis_form_max_boundary_velocity_mps", "thesis_form_central_fd_error_m",
                         "thesis_form_max_velocity_jump_mps"});
  double analytic = 0, fd = 0, low = 0, thesis_v = 0, thesis_fd = 0, thesis_jump = 0, speedup = 0;
  std::size_t slides = 0, bad_landings = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Row& r = rows[i];
    analytic = std::max(analytic, r.analytic);
    fd = std::max({fd, r.fd_raw, r.fd_random, r.fd_smoothed});
    low = std::max({low, r.slide_raw.max_low_motion, r.slide_smoothed.max_low_motion});
    slides += r.slide_raw.violations + r.slide_smoothed.violations;
    bad_landings += !r.land_raw + !r.land_smoothed;
    thesis_v = std::max(thesis_v, r.thesis_boundary_velocity);
    thesis_fd = std::max(thesis_fd, r.thesis_fd);
    thesis_jump = std::max(thesis_jump, r.thesis_jump);
    speedup += r.raw_duration / r.smoothed_duration / static_cast<double>(count);
    csv.add_row({static_cast<long long>(i), static_cast<long long>(r.transitions), r.raw_duration, r.smoothed_duration,
                 r.analytic, r.fd_raw, r.fd_random, r.fd_smoothed, r.slide_raw.max_low_motion,
                 r.slide_smoothed.max_low_motion, static_cast<long long>(r.land_raw),
                 static_cast<long long>(r.land_smoothed), r.thesis_boundary_velocity, r.thesis_fd, r.thesis_jump});
  }
  csv.write(ctx.artifact("zmp_identity.csv"));

  support::ClaimResult res;
  res.artifacts = {"zmp_identity.csv"};
  char line[320];
  std::snprintf(line, sizeof line,
                "max |p - Z(x)| by central differences at every 5 ms sample: %.2e m (raw, random and smoothed overlaps, "
                "%zu random walks); %zu sliding samples, %zu wrong landings",
                fd, count, slides, bad_landings);
  res.ours = line;
  char a[64], f[64], l[64], tv[64], tf[64];
  std::snprintf(a, sizeof a, "%.2e m", analytic);
  std::snprintf(f, sizeof f, "%.2e m", fd);
  std::snprintf(l, sizeof l, "%.2e m, %zu over 1 mm", low, slides);
  std::snprintf(tv, sizeof tv, "%.3f m/s", thesis_v);
  std::snprintf(tf, sizeof tf, "%.2e m", thesis_fd);
  res.comparisons = {
      {"g1(p1) + g2(p2) - Z(g1(x1) + g2(x2)), analytic CoM'', random overlaps in [0, T]", "0 (eq. 4.23)", a},
      {"same, CoM'' by central differences of the 5 ms samples, every sample (junctions and ends included)",
       "0 (within 2e-4 m asked)", f},
      {"largest motion of a foot below h_clear between two samples (raw and smoothed)", "none (feet lift, §4.2.1)", l},
      {"walks whose feet do not land where the steps compose", "none", std::to_string(bad_landings)},
      {"thesis's form (cubic shift, x'(0) from x(T) = b): largest |x'(0)|, |x'(T)|", "neglected (§4.2.1)", tv},
      {"thesis's form: central-difference error at 5 ms (velocity jumps at the junctions)", "not stated", tf}};
  res.measured = {{"sequences", count}, {"max_analytic_error_m", analytic}, {"max_central_fd_error_5ms_m", fd},
                  {"max_low_foot_motion_m", low}, {"sliding_samples", slides}, {"wrong_landings", bad_landings},
                  {"mean_speedup_smoothed", speedup}, {"thesis_form_max_boundary_velocity_mps", thesis_v},
                  {"thesis_form_max_central_fd_error_m", thesis_fd}, {"thesis_form_max_velocity_jump_mps", thesis_jump},
                  {"gait", robot.to_json()["gait"]}, {"seed", ctx.seed}};
  res.details =
      "Random walks of 1-5 transitions (x in [-0.2, 0.35] m, |y| in [0.12, 0.32] m, |theta| <= 25 deg, each swing at "
      "one of the gait's via-point heights), each three ways: raw, with every overlap drawn uniformly in [0, T] (the "
      "identity holds for any overlap, physical or not, for a pendulum of one height: these walks keep the waist at "
      "its height, the premise of (4.23)), and smoothed by §4.2.2 (the overlaps of smooth() under the kinematic "
      "check). Raw and smoothed walks lower the waist during the swings of long steps; their check uses the general "
      "form p = x - z x''/(z'' + g) of a CoM at height z. Every half-step starts and ends "
      "with the CoM at rest (planners/wpg/lipm.hpp), so the sum of g-operators is C^2 everywhere and (4.23) holds "
      "across the junctions: the check recomputes the ZMP from the sampled CoM by the central three-point second "
      "difference at every 5 ms output sample, with no one-sided stencil (before the first and after the last sample "
      "the robot stands still); the remaining error is the stencil's truncation, h^2/12 x''''/w^2. The sliding check "
      "measures, between two samples, the motion of the farthest point of each sole that is below h_clear (1 mm "
      "allowed); the landing check compares each ground contact of each foot with the composed steps and requires "
      "the foot to stay put while on the ground. The thesis's form (BoundarySolve::closed_form) on the same raw walks "
      "is reported beside: its boundary velocities are what §4.2.1 neglects, and the central stencil sees them.";
  if (analytic <= 1e-12 && fd <= 2e-4 && slides == 0 && bad_landings == 0) {
    res.verdict = support::Verdict::reproduced;
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = "the ZMP identity, the sliding or the landing check fails (1e-12 analytic, 2e-4 m by central "
                 "differences at 5 ms, 1 mm per sample below h_clear)";
  }
  return res;
}

}  // namespace

support::Claim zmp_identity_claim() {
  return {"eq-4.23", "§4.2.2, eq. (4.23)", "Overlaps keep the ZMP equations exact",
          "g1_D(p_y1) + g2_D(p_y2) = Z(g1_D(y1) + g2_D(y2)) for 0 <= D <= T: the smoothed CoM and ZMP still satisfy "
          "the linear inverted pendulum equations (4.1)-(4.2)",
          run_zmp_identity};
}

}  // namespace footlab::planners::wpg
