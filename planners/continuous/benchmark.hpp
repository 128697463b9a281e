#pragma once
// Phase 1 measured with OMPL's own ompl::tools::Benchmark, so that the results are an OMPL
// benchmark log (Planner Arena reads it) and, with write_planner_arena_db, the same results as
// an SQLite database in Planner Arena's schema. After every run, phase 2 (Algorithm 4) turns the
// path into steps: the "steps INTEGER" and "phase2 time REAL" run properties.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "planners/continuous/pipeline.hpp"

namespace footlab::planners::continuous {

struct BenchmarkRequest {
  std::string experiment;            // the experiment's name in the log
  std::vector<std::string> planners;
  unsigned runs = 10;
  double time_limit = 5;
  double resolution = PhaseOneOptions{}.resolution;
  double range = PhaseOneOptions{}.range;  // 0: Φ's radius
  bool simplify = true;  // OMPL's simplifier on the found path before phase 2 (timed with phase 2)
};

struct BenchmarkRun {
  bool solved = false, steps_complete = false;
  double time_s = 0, phase_two_s = 0;
  double cpu_s = 0;  // phase 1's CPU time (the process's: OMPL solves in a thread of its own)
  std::size_t steps = 0;
};

struct BenchmarkExperiment {
  std::map<std::string, std::vector<BenchmarkRun>> runs;  // by planner name (ours)
  std::string log;   // the log file written
};

// One start and goal, every planner `runs` times, in interleaved rounds (each planner once a
// round); the log goes to `log` (one experiment of `runs` runs a planner).
BenchmarkExperiment run_benchmark(const Checkers& checkers, const PhiConfig& start_config, const Footprint& start,
                                  const GoalDisk& goal, const BenchmarkRequest& request, const std::filesystem::path& log);

// Reads OMPL benchmark logs (the format saveResultsToFile writes) into an SQLite database with
// Planner Arena's tables: experiments, plannerConfigs, enums, runs (one column per run
// property, spaces turned into underscores) and progress. Replaces the file.
void write_planner_arena_db(const std::vector<std::filesystem::path>& logs, const std::filesystem::path& db);

}  // namespace footlab::planners::continuous
