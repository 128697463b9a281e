#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "planners/wpg/trajectory_io.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::preview {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_preview_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(Cli, PreviewWritesTheSequenceColumnsThenTheReference) {
  const fs::path steps = scratch("STEPS.json"), csv = scratch("TRAJ.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.2, -0.19, 0], [0.2, 0.19, 10]]})");
  const auto r = testing::run_cli("wpg preview " + steps.string() + " -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(csv);
  std::string header;
  std::getline(in, header);
  std::string expected;
  for (const std::string& c : wpg::trajectory_columns()) expected += (expected.empty() ? "" : ",") + c;
  EXPECT_EQ(header, expected + ",zmp_ref_x,zmp_ref_y");
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  const support::Json traj = support::read_json_file(scratch("TRAJ.json"));
  EXPECT_EQ(rows, traj["samples"].get<int>());
  EXPECT_EQ(traj["z_c"].get<double>(), 0.8);
  EXPECT_EQ(traj["preview"]["horizon_samples"].get<int>(), 320);
  EXPECT_TRUE(traj["all_reachable"].get<bool>());
}

TEST(Cli, PreviewBadInputIsOneLine) {
  const fs::path bad = scratch("BAD.json"), out = scratch("X.csv");
  support::write_file_atomic(bad, R"({"first_support": "left", "steps": [[0.2, -0.19]]})");
  fs::remove(out);
  const auto r = testing::run_cli("wpg preview " + bad.string() + " -o " + out.string());
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_FALSE(fs::exists(out));
  const auto h = testing::run_cli("wpg preview " + bad.string() + " --horizon 0 -o " + out.string());
  EXPECT_TRUE(testing::is_one_line_input_error(h)) << h.err;
  EXPECT_NE(h.err.find("--horizon"), std::string::npos);
}

}  // namespace
}  // namespace footlab::planners::preview
