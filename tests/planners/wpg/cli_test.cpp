#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "planners/wpg/trajectory_io.hpp"
#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/motion_file.hpp"

namespace footlab::planners::wpg {
namespace {

namespace fs = std::filesystem;

using testing::run_cli;
using testing::is_one_line_input_error;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_wpg_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(Cli, SequenceWritesTheCsvColumnsAndTrajJson) {
  const fs::path steps = scratch("STEPS.json"), csv = scratch("TRAJ.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.2, -0.19, 0], [0.2, 0.19, 10]]})");
  const auto r = run_cli("wpg sequence " + steps.string() + " --smooth -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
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
  EXPECT_LT(traj["duration_s"].get<double>(), 0.8 * 4 * robot::default_robot().gait.T);  // smoothed: faster than raw
  EXPECT_EQ(rows, traj["samples"].get<int>());
  // A bare STEPS.json: the first support foot at the origin; the legs replay from the file.
  const testing::MotionFile f = testing::read_motion_file(csv);
  testing::expect_first_support_at(f, robot::Side::left, 0, 0, 0);
  testing::expect_legs_replay(f, robot::default_robot());
}

// --dynamic-filter: the waist columns leave the CoM's, the legs still replay from them onto the
// soles' columns, and TRAJ.json says what the filter did; the preview generator refuses it.
TEST(Cli, SequenceWithTheDynamicFilterMovesTheWaist) {
  const fs::path steps = scratch("FILTER_STEPS.json"), csv = scratch("FILTER.csv");
  support::write_file_atomic(steps, R"({"first_support": "left", "steps": [[0.2, -0.19, 0], [0.2, 0.19, 10]]})");
  const auto r = run_cli("wpg sequence " + steps.string() + " --dynamic-filter -o " + csv.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json traj = support::read_json_file(scratch("FILTER.json"));
  ASSERT_TRUE(traj.contains("dynamic_filter")) << traj.dump();
  const support::Json& filter = traj["dynamic_filter"];
  EXPECT_LT(filter["max_zmp_deviation_after_m"].get<double>(), 0.5 * filter["max_zmp_deviation_before_m"].get<double>());
  const testing::MotionFile f = testing::read_motion_file(csv);
  double largest = 0;
  for (std::size_t i = 0; i < f.rows.size(); ++i)
    largest = std::max(largest, std::hypot(f.at(i, "waist_x") - f.at(i, "com_x"), f.at(i, "waist_y") - f.at(i, "com_y")));
  EXPECT_NEAR(largest, filter["max_waist_offset_m"].get<double>(), 1e-6);
  EXPECT_GT(largest, 0.01);
  testing::expect_legs_replay(f, robot::default_robot());
  const auto preview = run_cli("wpg sequence " + steps.string() + " --generator preview --dynamic-filter -o " + csv.string());
  EXPECT_TRUE(is_one_line_input_error(preview)) << preview.err;
  const auto step = run_cli("wpg step --step 0.2,-0.22,0 --dynamic-filter --json");
  ASSERT_EQ(step.exit_code, 0) << step.err;
  const support::Json answer = support::Json::parse(step.out);
  EXPECT_EQ(answer["dynamic_filter"]["scale"].get<double>(), 1.0) << step.out;
  EXPECT_LT(answer["terms"]["zmp_deviation"]["max_m"].get<double>(), 0.01) << step.out;
}

TEST(Cli, StepAndBadInput) {
  const auto step = run_cli("wpg step --step 0.2,-0.19,10 --json");
  ASSERT_EQ(step.exit_code, 0) << step.err;
  const support::Json answer = support::Json::parse(step.out);
  EXPECT_TRUE(answer.contains("f_sigma")) << step.out;
  const auto short_step = run_cli("wpg step --step 0.2,-0.19");
  EXPECT_TRUE(is_one_line_input_error(short_step)) << short_step.err;
  EXPECT_NE(short_step.err.find("--step"), std::string::npos) << short_step.err;
  const fs::path bad = scratch("BAD.json"), out = scratch("X.csv");
  support::write_file_atomic(bad, R"({"first_support": "middle", "steps": [[0.2, -0.19, 0]]})");
  fs::remove(out);
  const auto sequence = run_cli("wpg sequence " + bad.string() + " -o " + out.string());
  EXPECT_TRUE(is_one_line_input_error(sequence)) << sequence.err;
  EXPECT_NE(sequence.err.find("first_support"), std::string::npos) << sequence.err;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace footlab::planners::wpg
