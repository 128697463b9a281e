#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "planners/wpg/trajectory_io.hpp"
#include "support/files.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {
namespace {

namespace fs = std::filesystem;

int run(const std::string& args) {
  const int status = std::system((std::string(FOOTLAB_CLI) + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_wpg_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(Cli, SequenceWritesTheCsvColumnsAndTrajJson) {
  const fs::path steps = scratch("STEPS.json"), csv = scratch("TRAJ.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.2, -0.19, 0], [0.2, 0.19, 10]]})");
  ASSERT_EQ(run("wpg sequence " + steps.string() + " --smooth -o " + csv.string()), 0);
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::string expected;
  for (const std::string& c : trajectory_columns()) expected += (expected.empty() ? "" : ",") + c;
  EXPECT_EQ(header, expected);
  EXPECT_EQ(expected.substr(0, 13), "t,com_x,com_y");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  const support::Json traj = support::read_json_file(scratch("TRAJ.json"));
  for (const char* key : {"z_c", "g", "T", "t1", "t2", "overlaps"}) EXPECT_TRUE(traj.contains(key)) << key;
  EXPECT_EQ(traj["overlaps"].size(), 3u);
  EXPECT_LT(traj["duration_s"].get<double>(), 4.0);
  EXPECT_EQ(rows, traj["samples"].get<int>());
}

TEST(Cli, StepAndBadInput) {
  EXPECT_EQ(run("wpg step --step 0.2,-0.19,10 --json"), 0);
  EXPECT_EQ(run("wpg step --step 0.2,-0.19"), 2);
  const fs::path bad = scratch("BAD.json");
  support::write_file_atomic(bad, R"({"first_support": "middle", "steps": [[0.2, -0.19, 0]]})");
  EXPECT_EQ(run("wpg sequence " + bad.string() + " -o " + scratch("X.csv").string()), 2);
}

}  // namespace
}  // namespace footlab::planners::wpg
