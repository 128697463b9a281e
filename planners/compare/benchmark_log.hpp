#pragma once
// OMPL's benchmark log, the text of ompl::tools::Benchmark's saveResultsToStream that Planner
// Arena's scripts read (and continuous::write_planner_arena_db turns into its SQLite database),
// written for planners that do not run through ompl::tools::Benchmark: footlab's discrete
// planners, and its continuous pipeline measured as a whole (phases 1 and 2).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace footlab::planners::compare {

struct LogProperty {
  std::string name, type;  // type: REAL, INTEGER or BOOLEAN
};

struct LogPlanner {
  std::string name;
  std::vector<std::string> settings;           // "key = value" lines (the common properties)
  std::vector<LogProperty> properties;         // of every run
  std::vector<std::vector<std::string>> runs;  // one value per property
};

struct BenchmarkLog {
  std::string experiment, host, date;
  std::string setup;  // free text: the scene and the budgets
  std::uint64_t seed = 0;
  double time_limit_s = 0, total_s = 0;
  unsigned runs_per_planner = 0;
  std::vector<LogPlanner> planners;
  // InternalError if a run's width differs from its planner's properties.
  std::string text() const;
  void write(const std::filesystem::path& path) const;  // atomically
};

}  // namespace footlab::planners::compare
