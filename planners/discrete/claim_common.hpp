#pragma once
// What the planning claims share: the transition model and its swept volumes (built once per
// process, coarse at quick scale), the reconstructed setups, trials over seeds and their summary.
#include <memory>
#include <string>
#include <vector>

#include "planners/discrete/simple_setup.hpp"
#include "support/claim.hpp"
#include "support/csv.hpp"
#include "support/text.hpp"

namespace footlab::planners::discrete {

// The swept volumes of the model of §5.1.1 with meshes: at quick scale the swept helper's coarse
// build (SweptBuildOptions::coarse), at full scale the default one. Built once per process and
// scale; `seconds` receives the build time of the first call. With `swing_heights`, the volumes
// of every kept pair of the gait's swing heights (default_swing_model) instead of the model at
// the gait's via_z alone.
std::shared_ptr<const SweptVolumes> claim_volumes(const support::ClaimContext& ctx, double* seconds = nullptr,
                                                  bool swing_heights = false);

// examples/setup1-bedroom.json (1) or examples/setup2-local-minimum.json (2).
const scene::Scene& reconstructed_setup(int which);
inline constexpr double kSetupPointSpacing = 0.1;  // m: 255 points on Setup 1, 76 on Setup 2

struct TrialSummary {
  std::size_t trials = 0, successes = 0;
  double mean_time_s = 0, median_time_s = 0, max_time_s = 0;
  double mean_steps = 0, mean_checks = 0, median_iterations = 0;  // steps over the successes
  double median_steps = 0, median_checks = 0;
  // The first plans (before shortening), over the successes: steps, time, and the collision
  // checks made until then (what §5.4 counts "before finding a solution").
  double mean_steps_first = 0, mean_time_first_s = 0, median_time_first_s = 0, mean_checks_first = 0, median_checks_first = 0;
  double mean_turn_deg = 0;  // scene::total_turn_deg, over the successes
  std::uint64_t exact_rejections = 0;                    // over all runs
  double success_rate() const { return trials ? double(successes) / trials : 0; }
};
TrialSummary summarise(const std::vector<SolveResult>& runs);

// `count` runs of `planner` with seeds derive_seed(ctx.seed, i), on ctx.jobs threads (each
// run single-threaded; the results do not depend on the thread count, the times do).
std::vector<SolveResult> run_trials(const support::ClaimContext& ctx, const SimpleSetup& setup,
                                    const std::string& planner, std::size_t count, const Termination& termination,
                                    const std::string& label, const PlannerSettings& settings = {});

// One CSV row per run: setup, planner, seed, found, status, time_s, steps, collision_checks,
// tree_nodes, iterations, steps_first, time_first_s, checks_first, exact_checks, exact_rejections.
support::CsvTable runs_table();
void add_runs(support::CsvTable& table, const std::string& setup, const std::vector<SolveResult>& runs);

}  // namespace footlab::planners::discrete
