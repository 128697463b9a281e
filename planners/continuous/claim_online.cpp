// ch6-online (§6.8): phases 2 and 3 by two threads once the continuous path is known — a builder
// that sets and smooths step k + 1 while an executor plays step k. Measured on the room's random
// goals (RRT-Connect paths): the builder's time per step against the step's duration, the time
// until the first step can start (thesis: under half a second), and whether every step was
// final before the executor needed it (played faster than real time, a stricter test).
#include <algorithm>

#include "planners/continuous/claims.hpp"
#include "planners/continuous/online_claim_runs.hpp"
#include "planners/continuous/pipeline.hpp"
#include "planners/continuous/room_goals.hpp"
#include "planners/view/walk_view.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/csv.hpp"
#include "support/figure.hpp"
#include "support/progress.hpp"
#include "support/text.hpp"

namespace footlab::planners::continuous {

namespace {

support::ClaimResult run(const support::ClaimContext& ctx) {
  const std::size_t goal_count = online_claim_goals(ctx);
  const double speed = online_claim_playback_speed(ctx);
  const std::unique_ptr<OnlineClaimSetup> setup = online_claim_setup(ctx);
  const scene::Scene& room = setup->room;
  const robot::Robot& raw = setup->raw;

  support::CsvTable csv({"goal", "step", "build_s", "duration_s", "ready_at_s", "needed_at_s"});
  support::Progress bar("ch6-online goals", goal_count, ctx.progress);
  double worst_ratio = 0, worst_first = 0, sum_build = 0, sum_duration = 0, raw_total = 0, final_total = 0;
  std::size_t steps = 0, late = 0, incomplete = 0, planned = 0;
  std::vector<double> xs, builds, durations;
  std::vector<std::string> views;  // the 3D view of the first goal's motion
  for (std::size_t g = 0; g < goal_count; ++g) {
    const std::optional<OnlineResult> online = online_claim_goal(*setup, g, speed);
    bar.advance();
    if (!online) continue;
    ++planned;
    const OnlineResult& on = *online;
    incomplete += !on.complete;
    worst_first = std::max(worst_first, on.first_step_ready_s);
    raw_total += on.raw_duration_s, final_total += on.final_duration_s;
    if (views.empty() && on.complete && on.motion.size() > 0) {
      // The online motion is in the room's frame (its first sample's support foot on the start).
      view::WalkView v;
      v.scene = &room;
      for (const Footprint& f : on.footprints) v.footprints.push_back(to_scene(f));
      v.title = "room, goal " + std::to_string(g + 1) + ": the online motion";
      views = view::walk_view_artifacts(ctx, "online-walk", raw,
                                        view::motion_of(raw, wpg::sample(raw, on.motion, raw.gait.sample_dt)), v);
    }
    for (std::size_t k = 0; k < on.steps.size(); ++k) {
      const OnlineStep& s = on.steps[k];
      csv.add_row({static_cast<long long>(g + 1), static_cast<long long>(k), s.build_s, s.duration_s, s.ready_at_s, s.needed_at_s});
      worst_ratio = std::max(worst_ratio, s.build_s / s.duration_s);
      sum_build += s.build_s, sum_duration += s.duration_s;
      late += s.ready_at_s > s.needed_at_s + 1e-9;
      ++steps;
      xs.push_back(static_cast<double>(xs.size())), builds.push_back(s.build_s), durations.push_back(s.duration_s);
    }
  }
  bar.finish();
  csv.write(ctx.artifact("ch6-online.csv"));
  support::LinePlot plot;
  plot.title = "phases 2 + 3 per step against the step's duration";
  plot.x_label = "step (all goals)", plot.y_label = "s";
  plot.y_log = true;
  plot.add("builder time (Algorithm 4 + smoothing)", xs, builds, support::Series::Style::points);
  plot.add("step duration (smoothed motion)", xs, durations, support::Series::Style::points);
  if (!xs.empty()) plot.save(ctx.artifact("ch6-online.png"));

  using support::format_measured;
  support::ClaimResult r;
  r.artifacts = {"ch6-online.csv"};
  if (!xs.empty()) r.artifacts.push_back("ch6-online.png");
  r.artifacts.insert(r.artifacts.end(), views.begin(), views.end());
  r.comparisons = {
      {"time until the first step can start (worst goal)", "< 0.5 s", format_measured(worst_first) + " s"},
      {"phases 2 + 3 per step / step duration (worst step)", "much less than 1", format_measured(worst_ratio)},
      {"mean builder time per step", "-", steps ? format_measured(sum_build / steps) + " s" : "-"},
      {"mean step duration (smoothed)", "-", steps ? format_measured(sum_duration / steps) + " s" : "-"},
      {"steps final after the executor needed them", "0", std::to_string(late) + " of " + std::to_string(steps) + " (played " + format_measured(speed) + "x real time, simulated clock)"},
      {"smoothed / raw duration", "up to 3x faster", raw_total > 0 ? format_measured(raw_total / final_total) + "x faster" : "-"}};
  r.measured = {{"goals", goal_count}, {"planned", planned}, {"steps", steps}, {"worst_first_step_s", worst_first},
                {"worst_build_over_duration", worst_ratio}, {"late_steps", late}, {"incomplete", incomplete},
                {"playback_speed", speed}, {"speedup", raw_total > 0 ? raw_total / final_total : 0}};
  r.ours = "first step after " + format_measured(worst_first) + " s (worst), builder/duration <= " + format_measured(worst_ratio) + ", " +
           std::to_string(late) + " late steps of " + std::to_string(steps);
  const bool ok = planned == goal_count && incomplete == 0 && steps > 0 && worst_first < 0.5 && worst_ratio < 1 && late == 0;
  r.verdict = ok ? support::Verdict::reproduced : support::Verdict::deviates;
  if (!ok)
    r.reason = (planned < goal_count ? "phase 1 failed on some goals; " : std::string()) + (incomplete ? "phase 2 stopped on some goals; " : "") +
               (worst_first >= 0.5 ? "the first step took 0.5 s or more; " : "") + (worst_ratio >= 1 ? "a step took longer to build than to play; " : "") +
               (late ? "some steps were late; " : "");
  r.details = "Builder and executor (planners/continuous/online.cpp) on a simulated clock, as the replanner's: the builder's "
              "time is its thread's CPU time and the executor's schedule is computed from it, so that the deadlines are checked "
              "without playing the walk and the machine's load does not move them (`plan continuous --realtime` runs them as two "
              "threads on the wall clock). Step k is final when the overlaps up to the "
              "one joining it to step k + 1 are set; the executor plays " + format_measured(speed) + " times faster than real time, so "
              "'ready before needed' is checked with that much less slack than on the robot. Raw steps are ∩-shaped half-steps "
              "(T = " + format_measured(raw.gait.T) + " s); smoothing checks the real bodies against the room's boxes with FCL.";
  return r;
}

}  // namespace

support::Claim online_claim() {
  return {"ch6-online", "§6.8", "two threads: build and smooth step k+1 while step k plays",
          "the time to construct and smooth one step is much less than its duration; the robot starts moving less than half a "
          "second after the path is found, and every step is ready before it is needed",
          run};
}

}  // namespace footlab::planners::continuous
