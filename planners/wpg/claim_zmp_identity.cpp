// Claim eq-4.23: the overlap operators keep the linear inverted pendulum exact.
#include <cmath>
#include <cstdio>

#include "planners/robot/robot_model.hpp"
#include "planners/wpg/claims.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/zmp_check.hpp"
#include "support/csv.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::planners::wpg {

namespace {

support::ClaimResult run_zmp_identity(const support::ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const Pendulum pendulum{robot.gait.z_c, robot.gait.g};
  const std::size_t count = ctx.quick() ? 24 : 400;
  const double fine_h = 0.0002, output_h = robot.gait.sample_dt;
  struct Row {
    int transitions = 0;
    double duration = 0;
    ZmpIdentityCheck fine, output_central;
  };
  std::vector<Row> rows(count);
  support::Progress bar("eq-4.23", count, ctx.progress);
  support::parallel_for(count, ctx.jobs, [&](std::size_t i) {
    support::Rng rng(support::derive_seed(ctx.seed, i));
    const Side first = rng.coin(0.5) ? Side::left : Side::right;
    const int transitions = static_cast<int>(rng.between(1, 5));
    Sequence seq = make_walk(robot, first, random_steps(rng, first, transitions));
    randomise_overlaps(rng, seq);
    rows[i] = {transitions, seq.duration(), check_zmp_identity(seq, pendulum, fine_h, true),
               check_zmp_identity(seq, pendulum, output_h, false)};
    bar.advance();
  });
  bar.finish();

  support::CsvTable csv({"sequence", "transitions", "duration_s", "max_analytic_error_m", "max_fd_error_m_h0.5ms",
                         "one_sided_samples", "max_fd_error_m_h5ms_central", "max_com_velocity_jump_mps"});
  double analytic = 0, fd = 0, central5 = 0, jump = 0;
  std::size_t points = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const Row& r = rows[i];
    analytic = std::max({analytic, r.fine.max_analytic_error, r.output_central.max_analytic_error});
    fd = std::max(fd, r.fine.max_fd_error);
    central5 = std::max(central5, r.output_central.max_fd_error);
    jump = std::max(jump, r.fine.max_velocity_jump);
    points += r.fine.points;
    csv.add_row({static_cast<long long>(i), static_cast<long long>(r.transitions), r.duration, r.fine.max_analytic_error,
                 r.fine.max_fd_error, static_cast<long long>(r.fine.one_sided), r.output_central.max_fd_error,
                 r.fine.max_velocity_jump});
  }
  csv.write(ctx.artifact("zmp_identity.csv"));

  support::ClaimResult res;
  res.artifacts = {"zmp_identity.csv"};
  char line[320];
  std::snprintf(line, sizeof line, "max |p - Z(x)|: %.2e m analytic, %.2e m by finite differences (h = 0.2 ms), over %zu random smoothed sequences",
                analytic, fd, count);
  res.ours = line;
  char a[64], f[64], c[64], j[64];
  std::snprintf(a, sizeof a, "%.2e m", analytic);
  std::snprintf(f, sizeof f, "%.2e m", fd);
  std::snprintf(c, sizeof c, "%.2e m", central5);
  std::snprintf(j, sizeof j, "%.3f m/s", jump);
  res.comparisons = {{"g1(p1) + g2(p2) - Z(g1(x1) + g2(x2)), analytic CoM''", "0 (eq. 4.23)", a},
                     {"same, CoM'' by finite differences of sampled CoM (h = 0.2 ms)", "0 (within 1e-6 m asked)", f},
                     {"same, central differences at the 5 ms output step", "not stated", c},
                     {"largest jump of CoM' at a half-step boundary", "neglected (§4.2.1)", j}};
  res.measured = {{"sequences", count}, {"points", points}, {"max_analytic_error_m", analytic},
                  {"max_fd_error_m", fd}, {"fd_step_s", fine_h}, {"max_fd_error_5ms_central_m", central5},
                  {"max_com_velocity_jump_mps", jump}, {"seed", ctx.seed}};
  res.details =
      "Random walks of 1-5 transitions (x in [-0.2, 0.3] m, |y| in [0.12, 0.32] m, |theta| <= 25 deg) with every "
      "overlap drawn uniformly in [0, T]. The analytic check evaluates CoM'' from the closed form (4.4) of each "
      "half-step inside the sum of g-operators. The finite-difference check differentiates sampled CoM positions; "
      "at half-step boundaries CoM' jumps by the x'(0), x'(T) that §4.2.1 neglects (CoM'' stays continuous), so "
      "a central stencil across a boundary would measure that jump, not Z: there a one-sided 4-point stencil on "
      "the smooth side is used. At the 5 ms output step the central-difference error is dominated by the "
      "truncation error h^2/12 x'''' (the cubic ZMP shift makes x'''' large) and by those velocity jumps.";
  if (analytic <= 1e-12 && fd <= 1e-6) {
    res.verdict = support::Verdict::reproduced;
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = "the ZMP identity does not hold within the tolerances (1e-12 analytic, 1e-6 m by differences)";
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
