#include "planners/continuous/benchmark.hpp"

#include <chrono>
#include <fstream>
#include <set>
#include <sstream>

#include <ompl/geometric/PathSimplifier.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <sqlite3.h>

#include "planners/continuous/ompl_problem.hpp"
#include "support/cpu_time.hpp"
#include "support/error.hpp"

namespace footlab::planners::continuous {

namespace {

// OMPL's Benchmark runs all runs of one planner, then all of the next: a slow spell of a shared
// machine then falls on one planner alone. This one runs the planners in rounds (every planner
// once per round, in the order added) and keeps the rounds as one experiment of `rounds` runs, so
// that its log reads as OMPL's own.
class InterleavedBenchmark : public ompl::tools::Benchmark {
 public:
  using Benchmark::Benchmark;
  void benchmark_in_rounds(Request request, unsigned rounds) {
    request.runCount = 1;
    CompleteExperiment all;
    for (unsigned round = 0; round < rounds; ++round) {
      benchmark(request);
      if (round == 0) {
        all = exp_;
        continue;
      }
      for (std::size_t p = 0; p < all.planners.size(); ++p) {
        PlannerExperiment& into = all.planners[p];
        const PlannerExperiment& from = exp_.planners[p];
        into.runs.insert(into.runs.end(), from.runs.begin(), from.runs.end());
        into.runsProgressData.insert(into.runsProgressData.end(), from.runsProgressData.begin(), from.runsProgressData.end());
      }
      all.totalDuration += exp_.totalDuration;
    }
    all.runCount = rounds;
    exp_ = std::move(all);
  }
};

}  // namespace

BenchmarkExperiment run_benchmark(const Checkers& c, const PhiConfig& start_config, const Footprint& start,
                                  const GoalDisk& goal, const BenchmarkRequest& request, const std::filesystem::path& log) {
  PhaseOneOptions options;
  options.planner = request.planners.front();
  options.resolution = request.resolution;
  options.range = request.range;
  og::SimpleSetupPtr ss = make_setup(c.planning, start_config, goal, options);
  InterleavedBenchmark b(*ss, request.experiment);
  std::map<std::string, std::string> ours;  // OMPL's planner name -> ours
  for (const std::string& name : request.planners) {
    ob::PlannerPtr p = make_planner(name, ss->getSpaceInformation(), extension_range(name, request.range, c.planning.model()));
    ours[p->getName()] = name;
    b.addPlanner(p);
  }
  BenchmarkExperiment result;
  double cpu0 = 0;
  b.setPreRunEvent([&](const ob::PlannerPtr&) { cpu0 = support::process_cpu_seconds(); });
  b.setPostRunEvent([&](const ob::PlannerPtr& planner, ompl::tools::Benchmark::RunProperties& run) {
    BenchmarkRun r;
    r.cpu_s = support::process_cpu_seconds() - cpu0;
    run["time CPU REAL"] = std::to_string(r.cpu_s);
    const ob::ProblemDefinitionPtr& pdef = planner->getProblemDefinition();
    r.solved = pdef->hasExactSolution();
    r.time_s = std::stod(run["time REAL"]);
    if (r.solved) {
      const auto t0 = std::chrono::steady_clock::now();
      og::PathGeometric found = *pdef->getSolutionPath()->as<og::PathGeometric>();
      if (request.simplify) og::PathSimplifier(ss->getSpaceInformation()).simplifyMax(found);
      const PathFunction path(c.construction.model(), orient_along_motion(c.planning, solution_configs(found)));
      const StepsResult steps = set_all_steps(c.construction, path, goal, start, c.steps_beyond_phi());
      r.phase_two_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      r.steps_complete = steps.complete;
      r.steps = steps.footprints.size() - 1;
      run["steps INTEGER"] = std::to_string(r.steps);
      run["steps complete BOOLEAN"] = r.steps_complete ? "1" : "0";
      run["steps beyond phi INTEGER"] = std::to_string(steps.count(StepSource::beyond_phi));
      run["phase2 time REAL"] = std::to_string(r.phase_two_s);
    }
    result.runs[ours[planner->getName()]].push_back(r);
  });
  b.benchmark_in_rounds(ompl::tools::Benchmark::Request(request.time_limit, 4096.0, 1, 0.05, false, false, false), request.runs);
  b.saveResultsToFile(log.string().c_str());
  result.log = log.string();
  return result;
}

namespace {

class Db {
 public:
  explicit Db(const std::filesystem::path& path) {
    if (sqlite3_open(path.string().c_str(), &db_) != SQLITE_OK) throw InputError(path.string(), "cannot open the database");
  }
  ~Db() { sqlite3_close(db_); }
  void exec(const std::string& sql) {
    char* error = nullptr;
    if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
      const std::string what = error ? error : "?";
      sqlite3_free(error);
      throw InternalError("sqlite: " + what + " in: " + sql.substr(0, 200));
    }
  }
  long long last_id() { return sqlite3_last_insert_rowid(db_); }
  static std::string quote(const std::string& s) {
    std::string q = "'";
    for (char ch : s) q += ch == '\'' ? std::string("''") : std::string(1, ch);
    return q + "'";
  }

 private:
  sqlite3* db_ = nullptr;
};

std::string column(const std::string& name) {
  std::string c = name;
  for (char& ch : c)
    if (ch == ' ') ch = '_';
  return "\"" + c + "\"";
}

std::string value(const std::string& v, const std::string& type) {
  if (v.empty()) return "NULL";
  if (type == "VARCHAR(128)" || type == "STRING" || type == "TEXT") return Db::quote(v);
  return v == "inf" ? "1e999" : v;
}

std::string rest_after(const std::string& line, const std::string& prefix) {
  return line.rfind(prefix, 0) == 0 ? line.substr(prefix.size()) : line;
}

}  // namespace

void write_planner_arena_db(const std::vector<std::filesystem::path>& logs, const std::filesystem::path& path) {
  std::filesystem::remove(path);
  Db db(path);
  db.exec("PRAGMA FOREIGN_KEYS = ON");
  db.exec("CREATE TABLE experiments (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512), totaltime REAL, "
          "timelimit REAL, memorylimit REAL, runcount INTEGER, version VARCHAR(128), hostname VARCHAR(1024), "
          "cpuinfo TEXT, date DATETIME, seed INTEGER, setup TEXT)");
  db.exec("CREATE TABLE plannerConfigs (id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512) NOT NULL, settings TEXT)");
  db.exec("CREATE TABLE enums (name VARCHAR(512), value INTEGER, description TEXT, PRIMARY KEY (name, value))");
  db.exec("CREATE TABLE runs (id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER, "
          "FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE, "
          "FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE)");
  db.exec("CREATE TABLE progress (runid INTEGER, time REAL, PRIMARY KEY (runid, time), "
          "FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE)");
  std::set<std::string> run_columns;
  db.exec("BEGIN");
  for (const auto& file : logs) {
    std::ifstream in(file);
    if (!in) throw InputError(file.string(), "cannot read the benchmark log");
    std::string line;
    auto next = [&] {
      if (!std::getline(in, line)) throw InputError(file.string(), "truncated benchmark log");
      return line;
    };
    auto first_word = [](const std::string& l) { return l.substr(0, l.find(' ')); };
    const std::string version = rest_after(next(), "OMPL version ");
    const std::string name = rest_after(next(), "Experiment ");
    const std::string count_line = next();  // "N experiment properties"
    const int props = std::stoi(first_word(count_line));
    for (int i = 0; i < props; ++i) next();
    const std::string host = rest_after(next(), "Running on ");
    const std::string date = rest_after(next(), "Starting at ");
    // A block "<<<|" ... "|>>>" (the end mark may follow the block's last text on its line).
    auto block = [&] {
      std::string text;
      next();  // <<<|
      for (;;) {
        const std::size_t end = next().find("|>>>");
        if (end != std::string::npos) return text + line.substr(0, end);
        text += line + "\n";
      }
    };
    const std::string setup = block(), cpu = block();
    const std::string seed = first_word(next()), time_limit = first_word(next()), memory = first_word(next()),
                      runs = first_word(next()), total = first_word(next());
    const int enums = std::stoi(first_word(next()));
    for (int i = 0; i < enums; ++i) {
      std::stringstream fields(next());
      std::string enum_name, description;
      std::getline(fields, enum_name, '|');
      for (int v = 0; std::getline(fields, description, '|'); ++v)
        db.exec("INSERT OR IGNORE INTO enums VALUES (" + Db::quote(enum_name) + ", " + std::to_string(v) + ", " + Db::quote(description) + ")");
    }
    db.exec("INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, seed, setup) VALUES (" +
            Db::quote(name) + ", " + total + ", " + time_limit + ", " + memory + ", " + runs + ", " + Db::quote(version) + ", " +
            Db::quote(host) + ", " + Db::quote(cpu) + ", " + Db::quote(date) + ", " + seed + ", " + Db::quote(setup) + ")");
    const long long experiment = db.last_id();
    const int planners = std::stoi(first_word(next()));
    for (int p = 0; p < planners; ++p) {
      const std::string planner = next();
      const int common = std::stoi(first_word(next()));
      std::string settings;
      for (int i = 0; i < common; ++i) settings += next() + "\n";
      db.exec("INSERT INTO plannerConfigs (name, settings) VALUES (" + Db::quote(planner) + ", " + Db::quote(settings) + ")");
      const long long planner_id = db.last_id();
      const int properties = std::stoi(first_word(next()));
      std::vector<std::pair<std::string, std::string>> cols;  // name, type
      for (int i = 0; i < properties; ++i) {
        const std::string l = next();
        const std::size_t space = l.rfind(' ');
        cols.emplace_back(l.substr(0, space), l.substr(space + 1));
        if (run_columns.insert(cols.back().first).second)
          db.exec("ALTER TABLE runs ADD COLUMN " + column(cols.back().first) + " " + cols.back().second);
      }
      const int run_count = std::stoi(first_word(next()));
      for (int r = 0; r < run_count; ++r) {
        std::stringstream fields(next());
        std::string names = "experimentid, plannerid", values = std::to_string(experiment) + ", " + std::to_string(planner_id), v;
        for (const auto& [col, type] : cols) {
          if (!std::getline(fields, v, ';')) break;
          if (!v.empty() && v.front() == ' ') v.erase(0, 1);
          names += ", " + column(col);
          values += ", " + value(v, type);
        }
        db.exec("INSERT INTO runs (" + names + ") VALUES (" + values + ")");
      }
      // Progress properties (none for the planners' defaults here): skipped to the end mark.
      while (next() != ".") {
      }
    }
  }
  db.exec("COMMIT");
}

}  // namespace footlab::planners::continuous
