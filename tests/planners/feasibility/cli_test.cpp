#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::feasibility {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_feasibility_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(Cli, StepPrintsFSigmaAndItsTerms) {
  const auto r = testing::run_cli("feasibility step --from 0,0.19,0 --to 0.05,0.2,3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::Json::parse(r.out);
  for (const char* t : {"self_collision", "joint_limits", "zmp_deviation", "zmp_variance"})
    EXPECT_TRUE(doc["terms"].contains(t)) << t;
  EXPECT_EQ(doc["feasible"].get<bool>(), doc["f_sigma"].get<double>() > 0);
  const auto bad = testing::run_cli("feasibility step --from 0,0.19 --to 0,0.19,0");
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("--from"), std::string::npos);
}

TEST(Cli, CheckPrintsOneValuePerLineInOrder) {
  const fs::path pts = scratch("points.txt");
  support::write_file_atomic(pts, "0 0.19 0 0.19\n# out of reach:\n0 0.19 0.9 0.19\n-0.25 0.29 0.25 0.29\n");
  const auto r = testing::run_cli("feasibility check --points " + pts.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string a, b, c, d;
  in >> a >> b >> c;
  EXPECT_GT(std::stod(a), 0);
  EXPECT_EQ(b, "-inf");
  EXPECT_LT(std::stod(c), 0);
  EXPECT_FALSE(in >> d);
  // The same value as `step` for the same step.
  const auto s = testing::run_cli("feasibility step --from 0,0.19,0 --to 0,0.19,0 --json");
  EXPECT_EQ(std::stod(a), support::Json::parse(s.out)["f_sigma"].get<double>());
  support::write_file_atomic(pts, "0 0.19 zero 0.19\n");
  const auto bad = testing::run_cli("feasibility check --points " + pts.string());
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("line 1"), std::string::npos);
}

}  // namespace
}  // namespace footlab::planners::feasibility
