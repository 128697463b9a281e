// The `footlab bounds` commands: answers and the handling of bad input (exit 2, one line).
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "bounds/leg_bound.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::bounds {
namespace {

using testing::CliResult;
using testing::run_cli;

void expect_input_error(const std::string& args, const std::string& fragment) {
  const CliResult r = run_cli(args);
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}

TEST(BoundsCli, LegJson) {
  const CliResult r = run_cli("bounds leg --dL 0.15 --dtheta 0.2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["bound"].get<double>(), leg_bound(Parameters{}, Variant::proof, 0.15, 0.2).bound, 1e-15);
  EXPECT_EQ(j["terms"].size(), 5u);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["largest_term"], "(4.51)");
}

TEST(BoundsCli, LegOutsideTheAssumptions) {
  const CliResult r = run_cli("bounds leg --dL 0.25 --dtheta 0 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_TRUE(j["bound"].is_null());
  EXPECT_EQ(j["failed_assumption"], "E.8");
}

TEST(BoundsCli, HausdorffAndTable) {
  const CliResult h = run_cli("bounds hausdorff --dx 0.03 --dy 0.04 --dtheta 0.1 --param lambda_max=2.5 --json");
  ASSERT_EQ(h.exit_code, 0) << h.err;
  EXPECT_GT(nlohmann::json::parse(h.out)["bound"].get<double>(), 0.05);
  const CliResult t = run_cli("bounds table --points 1000 --margins 0.5 --param lambda_max=2.9 --convention full --json");
  ASSERT_EQ(t.exit_code, 0) << t.err;
  const auto j = nlohmann::json::parse(t.out);
  EXPECT_EQ(j["rows"].size(), 1u);
  EXPECT_EQ(j["margins"].size(), 1u);
  EXPECT_LE(j["margins"][0]["margin"].get<double>(), 0.5);
}

TEST(BoundsCli, BadInput) {
  expect_input_error("bounds leg --dL 0.01 --dtheta 0 --param r_X=1", "unknown parameter");
  expect_input_error("bounds leg --dL -0.01 --dtheta 0", "--dL");
  expect_input_error("bounds leg --dL abc --dtheta 0", "--dL");
  expect_input_error("bounds leg --dL 0.01 --dtheta 0 --param gamma_max=1.1", "gamma_max");
  expect_input_error("bounds leg --dL 0.01 --dtheta 0 --variant exact", "--variant");
  expect_input_error("bounds hausdorff --dx 0.01 --dy 0 --dtheta nan", "--dtheta");
  expect_input_error("bounds table --points 12x", "--points");
  expect_input_error("bounds table --points 0", "--points");
  expect_input_error("bounds table --convention corner", "--convention");
}

}  // namespace
}  // namespace footlab::bounds
