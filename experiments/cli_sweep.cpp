// footlab sweep CONFIG.yaml [--out DIR] [--resume] [--shard i/n] [--jobs N]; under mpirun, over the ranks
// footlab sweep merge DIR... --out DIR
#include <cstdlib>
#include <iostream>

#include "experiments/catalog.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "experiments/sweep.hpp"
#include "experiments/sweep_mpi.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"

namespace footlab::experiments {

namespace {
struct SweepFlags {
  std::string config;
  std::string out;
  bool resume = false;
  std::string shard;  // empty: the Slurm array task's shard, else 1/1
  int jobs = support::hardware_jobs();
  bool quiet = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out = "sweep-merged";
};
}  // namespace

void add_sweep_command(CLI::App& root) {
  auto flags = std::make_shared<SweepFlags>();
  CLI::App* cmd = root.add_subcommand("sweep", "Run an experiment over a parameter grid x seeds (resumable, shardable)");
  cmd->add_option("config", flags->config, "Sweep config (YAML); see experiments/configs/");
  cmd->add_option("--out", flags->out, "Output folder (default: the config's name without .yaml)");
  cmd->add_flag("--resume", flags->resume, "Skip the runs already in OUT/runs.jsonl");
  cmd->add_option("--shard", flags->shard,
                  "Run the i-th of n disjoint parts (1 <= i <= n); default: the Slurm job array task's part "
                  "(SLURM_ARRAY_TASK_ID of SLURM_ARRAY_TASK_COUNT), else 1/1");
  cmd->add_option("--jobs", flags->jobs, "Worker threads")->check(CLI::Range(1, 256))->capture_default_str();
  cmd->add_flag("--quiet", flags->quiet, "No progress on the terminal");

  CLI::App* merge = cmd->add_subcommand("merge", "Merge the runs of several sweep folders (shards)");
  merge->add_option("dirs", flags->merge_dirs, "Sweep folders")->required();
  merge->add_option("--out", flags->merge_out, "Merged folder")->capture_default_str();
  merge->callback([flags] {
    const size_t n = merge_sweeps({flags->merge_dirs.begin(), flags->merge_dirs.end()}, flags->merge_out);
    std::cout << "footlab sweep merge: " << n << " runs in " << flags->merge_out << "/runs.jsonl, summary in "
              << flags->merge_out << "/summary.csv\n";
  });

  cmd->callback([cmd, flags] {
    if (cmd->got_subcommand("merge")) return;
    if (flags->config.empty()) throw InputError("sweep", "a config file is required (footlab sweep CONFIG.yaml)");
    const auto experiments = all_experiments();
    const SweepPlan plan = plan_sweep(flags->config, experiments);
    SweepOptions options;
    options.out = flags->out.empty() ? std::filesystem::path(flags->config).stem() : std::filesystem::path(flags->out);
    options.resume = flags->resume;
    std::string shard = flags->shard;
    if (shard.empty()) shard = slurm_array_shard([](const char* name) { return std::getenv(name); });
    std::tie(options.shard_index, options.shard_count) = parse_shard(shard.empty() ? "1/1" : shard);
    options.jobs = flags->jobs;
    options.progress = !flags->quiet;
    const support::Experiment* experiment = nullptr;
    for (const auto& e : experiments)
      if (e.name == plan.experiment) experiment = &e;
    bool is_root = true;
    const SweepOutcome outcome =
        launched_by_mpi() ? run_sweep_mpi(plan, *experiment, options, is_root) : run_sweep(plan, *experiment, options);
    if (!is_root) return;
    std::cout << "footlab sweep: " << outcome.ran << " runs done, " << outcome.skipped << " already there, of "
              << outcome.planned << " in this shard; " << (options.out / "runs.jsonl").string() << ", "
              << (options.out / "summary.csv").string() << "\n";
  });
}

}  // namespace footlab::experiments
