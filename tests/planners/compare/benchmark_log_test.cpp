// OMPL's benchmark log as footlab writes it for its own planners: Planner Arena's database is
// made from it (the reader of planners/continuous/benchmark.cpp), with every run's values in
// their columns, and a run of the wrong width is refused.
#include <gtest/gtest.h>

#include <filesystem>

#include <sqlite3.h>

#include "planners/compare/benchmark_log.hpp"
#include "planners/continuous/benchmark.hpp"
#include "support/error.hpp"

namespace footlab::planners::compare {
namespace {

namespace fs = std::filesystem;

BenchmarkLog two_planners() {
  BenchmarkLog log;
  log.experiment = "corridor";
  log.host = "test";
  log.date = "2026-12-25 00:00:00";
  log.setup = "a test scene\non two lines";
  log.seed = 7;
  log.time_limit_s = 2;
  log.total_s = 0.75;
  log.runs_per_planner = 2;
  for (const std::string name : {"rrt", "astar"}) {
    LogPlanner p;
    p.name = name;
    p.settings = {"planner = " + name};
    p.properties = {{"solved", "BOOLEAN"}, {"time", "REAL"}, {"steps", "INTEGER"}};
    p.runs = {{"1", "0.25", "12"}, {"0", "0.5", "0"}};
    log.planners.push_back(p);
  }
  return log;
}

double query(const fs::path& db, const std::string& sql) {
  sqlite3* handle = nullptr;
  EXPECT_EQ(sqlite3_open(db.c_str(), &handle), SQLITE_OK);
  sqlite3_stmt* statement = nullptr;
  EXPECT_EQ(sqlite3_prepare_v2(handle, sql.c_str(), -1, &statement, nullptr), SQLITE_OK) << sql;
  double value = -1;
  if (sqlite3_step(statement) == SQLITE_ROW) value = sqlite3_column_double(statement, 0);
  sqlite3_finalize(statement);
  sqlite3_close(handle);
  return value;
}

TEST(BenchmarkLog, PlannerArenasDatabaseIsMadeFromIt) {
  const fs::path dir = fs::temp_directory_path() / "footlab_benchmark_log_test";
  fs::create_directories(dir);
  two_planners().write(dir / "corridor.log");
  continuous::write_planner_arena_db({dir / "corridor.log"}, dir / "corridor.db");
  EXPECT_EQ(query(dir / "corridor.db", "SELECT COUNT(*) FROM runs"), 4);
  EXPECT_EQ(query(dir / "corridor.db", "SELECT COUNT(*) FROM plannerConfigs"), 2);
  EXPECT_EQ(query(dir / "corridor.db", "SELECT SUM(steps) FROM runs"), 24);
  EXPECT_EQ(query(dir / "corridor.db", "SELECT SUM(time) FROM runs"), 1.5);
  EXPECT_EQ(query(dir / "corridor.db", "SELECT seed FROM experiments"), 7);
}

TEST(BenchmarkLog, ARunOfTheWrongWidthIsRefused) {
  BenchmarkLog log = two_planners();
  log.planners[1].runs[0].pop_back();
  EXPECT_THROW(log.text(), InternalError);
}

}  // namespace
}  // namespace footlab::planners::compare
