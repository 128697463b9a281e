#include "planners/compare/benchmark_log.hpp"

#include <sstream>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::planners::compare {

std::string BenchmarkLog::text() const {
  std::ostringstream out;
  out << "OMPL version footlab\n"
      << "Experiment " << experiment << "\n"
      << "0 experiment properties\n"
      << "Running on " << host << "\n"
      << "Starting at " << date << "\n"
      << "<<<|\n" << setup << "\n|>>>\n"
      << "<<<|\n\n|>>>\n"  // no CPU information
      << seed << " is the random seed\n"
      << time_limit_s << " seconds per run\n"
      << "0 MB per run\n"
      << runs_per_planner << " runs per planner\n"
      << total_s << " seconds spent to collect the data\n"
      << "0 enum types\n"
      << planners.size() << " planners\n";
  for (const LogPlanner& p : planners) {
    out << p.name << "\n" << p.settings.size() << " common properties\n";
    for (const std::string& s : p.settings) out << s << "\n";
    out << p.properties.size() << " properties for each run\n";
    for (const LogProperty& prop : p.properties) out << prop.name << " " << prop.type << "\n";
    out << p.runs.size() << " runs\n";
    for (const auto& run : p.runs) {
      ensure(run.size() == p.properties.size(), "benchmark log: a run of " + p.name + " has the wrong width");
      for (const std::string& v : run) out << v << "; ";
      out << "\n";
    }
    out << ".\n";
  }
  return out.str();
}

void BenchmarkLog::write(const std::filesystem::path& path) const { support::write_file_atomic(path, text()); }

}  // namespace footlab::planners::compare
