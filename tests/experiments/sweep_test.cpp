#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <thread>

#include "experiments/sweep.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/rng.hpp"
#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace footlab;
using namespace footlab::experiments;
using support::Json;

namespace {

// A test experiment: a deterministic function of its parameters and seed, slow enough that a
// kill lands in the middle of a sweep.
support::Experiment slow_experiment(int millis) {
  support::Experiment e;
  e.name = "test.slow";
  e.description = "sleeps, then draws a number from its seed";
  e.defaults = {{"a", 1}, {"b", 0.5}, {"mode", "x"}};
  e.run = [millis](const support::JsonField& p, std::uint64_t seed) {
    std::this_thread::sleep_for(std::chrono::milliseconds(millis));
    support::Rng rng(seed * 1000003 + static_cast<std::uint64_t>(p["a"].as_int64()));
    return Json{{"value", rng.uniform() + p["b"].as_double()}, {"mode", p["mode"].as_string()}};
  };
  return e;
}

fs::path write_config(const fs::path& dir, const std::string& text) {
  support::write_file_atomic(dir / "config.yaml", text);
  return dir / "config.yaml";
}

std::map<std::string, Json> metrics_by_key(const fs::path& dir) {
  std::map<std::string, Json> out;
  for (const auto& r : read_runs(dir)) {
    EXPECT_FALSE(out.count(r["key"])) << "run " << r["key"] << " appears twice";
    out[r["key"]] = r["metrics"];
  }
  return out;
}

const char* kConfig = "experiment: test.slow\nseeds: 4\ngrid:\n  a: [1, 2, 3]\n  mode: [x, y]\nparams:\n  b: 2\n";

}  // namespace

TEST(Sweep, PlanIsTheGridTimesTheSeeds) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-plan");
  const auto plan = plan_sweep(write_config(dir, kConfig), {slow_experiment(0)});
  ASSERT_EQ(plan.runs.size(), 3u * 2u * 4u);
  EXPECT_EQ(plan.grid_keys, (std::vector<std::string>{"a", "mode"}));
  EXPECT_EQ(plan.runs[0].params["b"], 2.0);  // coerced to the default's type
  EXPECT_TRUE(plan.runs[0].params["b"].is_number_float());
  std::set<std::string> keys;
  for (const auto& r : plan.runs) keys.insert(r.key);
  EXPECT_EQ(keys.size(), plan.runs.size());
}

TEST(Sweep, ConfigErrorsNameFileAndField) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-errors");
  auto message = [&](const std::string& text) {
    try {
      plan_sweep(write_config(dir, text), {slow_experiment(0)});
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  EXPECT_EQ(message("experiment: test.slow\ngrid:\n  c: [1]\n"),
            (dir / "config.yaml").string() + ": grid.c: unknown parameter of test.slow (known: a, b, mode)");
  EXPECT_NE(message("experiment: nope\n").find("experiment: unknown experiment 'nope'"), std::string::npos);
  EXPECT_NE(message("experiment: test.slow\ngrid:\n  a: [1, 2.5]\n").find("grid.a[1]: expected an integer"),
            std::string::npos);
  EXPECT_NE(message("experiment: test.slow\nseeds: 0\n").find("seeds"), std::string::npos);
  EXPECT_NE(message("experiment: test.slow\ncolour: red\n").find("colour: unknown field"), std::string::npos);
}

TEST(Sweep, KilledSweepResumesToTheSameResults) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-kill");
  const auto experiment = slow_experiment(40);
  const auto plan = plan_sweep(write_config(dir, kConfig), {experiment});

  SweepOptions killed;
  killed.out = dir / "killed";
  killed.jobs = 2;
  killed.progress = false;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    run_sweep(plan, experiment, killed);
    ::_exit(0);
  }
  // Kill the child once a few runs are on disk, before it can finish.
  for (int i = 0; i < 400 && read_runs(killed.out).size() < 5; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const size_t survived = read_runs(killed.out).size();
  ASSERT_GE(survived, 5u);
  ASSERT_LT(survived, plan.runs.size());

  EXPECT_THROW(run_sweep(plan, experiment, killed), InputError);  // no silent overwrite
  killed.resume = true;
  const auto outcome = run_sweep(plan, experiment, killed);
  EXPECT_EQ(outcome.skipped, survived);
  EXPECT_EQ(outcome.ran, plan.runs.size() - survived);

  SweepOptions whole;
  whole.out = dir / "whole";
  whole.jobs = 3;
  whole.progress = false;
  run_sweep(plan, slow_experiment(0), whole);
  const auto resumed = metrics_by_key(killed.out);
  EXPECT_EQ(resumed.size(), plan.runs.size());
  EXPECT_EQ(resumed, metrics_by_key(whole.out));
  EXPECT_EQ(support::read_file(killed.out / "summary.csv"), support::read_file(whole.out / "summary.csv"));
  fs::remove_all(dir);
}

TEST(Sweep, ShardsAreDisjointAndMergeToTheWhole) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-shards");
  const auto experiment = slow_experiment(0);
  const auto plan = plan_sweep(write_config(dir, kConfig), {experiment});
  std::vector<fs::path> parts;
  size_t total = 0;
  for (size_t i = 0; i < 3; ++i) {
    SweepOptions o;
    o.out = dir / ("shard" + std::to_string(i));
    o.shard_index = i;
    o.shard_count = 3;
    o.progress = false;
    total += run_sweep(plan, experiment, o).ran;
    parts.push_back(o.out);
  }
  EXPECT_EQ(total, plan.runs.size());
  EXPECT_EQ(merge_sweeps(parts, dir / "merged"), plan.runs.size());
  SweepOptions whole;
  whole.out = dir / "whole";
  whole.progress = false;
  run_sweep(plan, experiment, whole);
  EXPECT_EQ(metrics_by_key(dir / "merged"), metrics_by_key(whole.out));
  EXPECT_EQ(support::read_file(dir / "merged" / "summary.csv"), support::read_file(whole.out / "summary.csv"));
  const std::string summary = support::read_file(whole.out / "summary.csv");
  EXPECT_EQ(summary.substr(0, summary.find('\n')), "a,mode,runs,value_median,value_min,value_max");
  EXPECT_EQ(std::count(summary.begin(), summary.end(), '\n'), 1 + 6);
  EXPECT_EQ(std::make_pair(size_t{1}, size_t{4}), parse_shard("2/4"));
  EXPECT_THROW(parse_shard("0/4"), InputError);
  EXPECT_THROW(parse_shard("5/4"), InputError);
  EXPECT_THROW(parse_shard("a/b"), InputError);
  fs::remove_all(dir);
}

TEST(Sweep, SlurmArrayTasksNumberTheShards) {
  auto env = [](std::map<std::string, std::string> vars) {
    return [vars](const char* name) -> const char* {
      auto it = vars.find(name);
      return it == vars.end() ? nullptr : it->second.c_str();
    };
  };
  EXPECT_EQ(slurm_array_shard(env({})), "");
  EXPECT_EQ(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}})), "1/8");
  EXPECT_EQ(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "8"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}})), "8/8");
  EXPECT_EQ(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "3"}})), "1/3");
  EXPECT_EQ(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "14"}, {"SLURM_ARRAY_TASK_MIN", "0"}, {"SLURM_ARRAY_TASK_STEP", "2"},
                                   {"SLURM_ARRAY_TASK_COUNT", "8"}})),
            "8/8");
  EXPECT_THROW(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "3"}})), InputError);  // no count
  EXPECT_THROW(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "9"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}})),
               InputError);
  EXPECT_THROW(slurm_array_shard(env({{"SLURM_ARRAY_TASK_ID", "x"}, {"SLURM_ARRAY_TASK_COUNT", "8"}})), InputError);
}

TEST(Sweep, HugeGridsAndMalformedLogsAreBadInput) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-limits");
  const auto experiment = slow_experiment(0);
  std::string grid = "experiment: test.slow\nseeds: 100\ngrid:\n  a: [";
  for (int i = 0; i < 200; ++i) grid += (i ? ", " : "") + std::to_string(i);
  grid += "]\n  mode: [";
  for (int i = 0; i < 100; ++i) grid += (i ? ", " : "") + std::string("m") + std::to_string(i);
  grid += "]\n";
  EXPECT_THROW(plan_sweep(write_config(dir, grid), {experiment}), InputError);  // 2,000,000 runs
  EXPECT_THROW(plan_sweep(write_config(dir, "experiment: test.slow\nparams:\n  a: 1e300\n"), {experiment}), InputError);
  EXPECT_EQ(plan_sweep(write_config(dir, "experiment: test.slow\nparams:\n  a: 1e3\n"), {experiment}).runs[0].params["a"], 1000);
  support::write_file_atomic(dir / "runs.jsonl", "{\"key\": 5, \"index\": 0, \"params\": {}, \"metrics\": {}}\n{}\n");
  EXPECT_THROW(read_runs(dir), InputError);
  support::write_file_atomic(dir / "runs.jsonl", "[1, 2]\n{}\n");
  EXPECT_THROW(read_runs(dir), InputError);
  fs::remove_all(dir);
}

// Found by the fuzz target `runs` (tests/fuzz/corpus/runs/missing-parameter.jsonl): a run without
// a parameter that the first run has used to read past the end of its params.
TEST(Sweep, SummaryOfRunsWithDifferentParameters) {
  const fs::path dir = footlab::testing::fresh_dir("sweep-missing-param");
  write_summary({Json::parse(R"({"index": 0, "params": {"a": 1, "mode": "x"}, "metrics": {"v": 1}})"),
                 Json::parse(R"({"index": 1, "params": {"mode": "x"}, "metrics": {"v": 3}})")},
                dir / "summary.csv");
  EXPECT_EQ(support::read_file(dir / "summary.csv"), "a,runs,v_median,v_min,v_max\n1,1,1,1,1\n,1,3,3,3\n");
  fs::remove_all(dir);
}
