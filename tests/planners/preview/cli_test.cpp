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

TEST(Cli, SequenceGeneratorPreviewWritesTheSameColumnsAndPassesItsChecks) {
  const fs::path steps = scratch("STRAIGHT.json"), csv = scratch("FAST.csv"), half = scratch("HALF.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.35, -0.19, 0, 0.1], [0.35, 0.19, 0, 0.1],
    [0.35, -0.19, 0, 0.1], [0.35, 0.19, 0, 0.1]], "final_swing_height": 0.1})");
  const auto r = testing::run_cli("wpg sequence " + steps.string() + " --generator preview -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto h = testing::run_cli("wpg sequence " + steps.string() + " -o " + half.string());
  ASSERT_EQ(h.exit_code, 0) << h.err;
  std::ifstream a(csv), b(half);
  std::string header_a, header_b;
  std::getline(a, header_a);
  std::getline(b, header_b);
  EXPECT_EQ(header_a, header_b);
  const support::Json traj = support::read_json_file(scratch("FAST.json"));
  EXPECT_EQ(traj["generator"].get<std::string>(), "preview");
  EXPECT_TRUE(traj["checks"]["passes"].get<bool>()) << traj["checks"].dump(1);
  EXPECT_LE(traj["seconds_per_step"].get<double>(), 1.6);  // 4 steps: the start and the stop weigh more
  const support::Json raw = support::read_json_file(scratch("HALF.json"));
  EXPECT_TRUE(raw["checks"]["passes"].get<bool>());
  EXPECT_GT(raw["seconds_per_step"].get<double>(), 4.0);
}

TEST(Cli, SequenceGeneratorBadInputIsOneLine) {
  const fs::path steps = scratch("ONE.json"), out = scratch("Y.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.2, -0.19, 0]]})");
  fs::remove(out);
  for (const std::string flags : {"--generator fast", "--generator preview --smooth", "--generator preview --single-support 0.1"}) {
    const auto r = testing::run_cli("wpg sequence " + steps.string() + " " + flags + " -o " + out.string());
    EXPECT_TRUE(testing::is_one_line_input_error(r)) << flags << ": " << r.err;
    EXPECT_FALSE(fs::exists(out)) << flags;
  }
}

}  // namespace
}  // namespace footlab::planners::preview
