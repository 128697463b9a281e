#pragma once
// Sweeps: a registered experiment run over a parameter grid x seeds on worker threads. Each
// finished run is one JSON line appended to DIR/runs.jsonl, flushed and fsync'd, so a killed
// sweep loses at most the runs in flight; --resume skips runs already there (keyed by a hash of
// experiment, parameters and seed); --shard i/n runs a disjoint part; merge joins shards.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

#include "support/experiment.hpp"

namespace footlab::experiments {

struct SweepPlan {
  std::string experiment;
  struct Run {
    std::size_t index;     // position in the expanded grid x seeds order
    support::Json params;  // every parameter of the experiment
    std::uint64_t seed;
    std::string key;       // hash of (experiment, params, seed)
  };
  std::vector<Run> runs;
  std::vector<std::string> grid_keys;  // the parameters that vary, in config order
};

// Reads and validates a YAML config:
//   experiment: NAME          (a registered experiment)
//   seeds: 3 | [s1, s2, ...]  (3 means seeds 1, 2, 3; default 1)
//   grid: {param: [v1, v2, ...], ...}   (cartesian product)
//   params: {param: value, ...}         (fixed values; others take the experiment's defaults)
SweepPlan plan_sweep(const std::filesystem::path& config, const std::vector<support::Experiment>& experiments);

struct SweepOptions {
  std::filesystem::path out = "sweep";
  bool resume = false;
  std::size_t shard_index = 0, shard_count = 1;  // 0-based index of the part to run
  int jobs = 1;
  bool progress = true;
};

struct SweepOutcome {
  std::size_t planned = 0, skipped = 0, ran = 0;
};

// The bookkeeping of one sweep: the runs of the selected shard still to do (the finished ones
// in out/runs.jsonl skipped under resume; InputError when it exists and resume is off), and the
// log each result is appended to, one line flushed and fsync'd per run (thread-safe).
class SweepLog {
 public:
  SweepLog(const SweepPlan& plan, const SweepOptions& options);
  ~SweepLog();
  SweepLog(const SweepLog&) = delete;
  SweepLog& operator=(const SweepLog&) = delete;

  const std::vector<const SweepPlan::Run*>& todo() const { return todo_; }
  void record(const SweepPlan::Run& run, const support::Json& metrics, double seconds);
  SweepOutcome finish();  // writes out/summary.csv

 private:
  const SweepPlan& plan_;
  std::filesystem::path out_;
  std::vector<const SweepPlan::Run*> todo_;
  SweepOutcome outcome_;
  int fd_ = -1;
  std::mutex mutex_;
};

// One run of the experiment: its metrics, and its wall time in `seconds`.
support::Json run_one(const support::Experiment& experiment, const SweepPlan::Run& run, double& seconds);

// Runs the plan's runs of the selected shard; writes out/runs.jsonl (appending) and, at the
// end, out/summary.csv. InputError when out/runs.jsonl exists and resume is off.
SweepOutcome run_sweep(const SweepPlan& plan, const support::Experiment& experiment, const SweepOptions& options);

// Reads the runs of a sweep folder (a torn last line from a killed process is ignored).
std::vector<support::Json> read_runs(const std::filesystem::path& dir);

// Merges the runs of several folders (duplicates by key kept once) into out/runs.jsonl and
// out/summary.csv. InputError if two folders disagree on the result of the same run.
std::size_t merge_sweeps(const std::vector<std::filesystem::path>& dirs, const std::filesystem::path& out);

// summary.csv: per grid point, the number of runs and median, min and max of every numeric metric.
void write_summary(const std::vector<support::Json>& runs, const std::filesystem::path& path);

// "i/n" with 1 <= i <= n -> (i - 1, n); InputError naming --shard otherwise.
std::pair<std::size_t, std::size_t> parse_shard(const std::string& text);

// The shard of a Slurm job array task, "i/n", from SLURM_ARRAY_TASK_ID, _MIN, _STEP and _COUNT
// as `getenv` reads them (--array=1-8 and --array=0-14:2 both number the tasks 1..n); empty when
// the variables are not set, InputError naming the variable when they are inconsistent.
std::string slurm_array_shard(const std::function<const char*(const char*)>& getenv);

}  // namespace footlab::experiments
