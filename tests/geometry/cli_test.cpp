// The CLI verbs end to end: flea plan (text, --json, --svg), phi random + convert, and errors.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace {
using footlab::testing::CliResult;
using footlab::testing::run_cli;
std::filesystem::path temp(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / "footlab_geometry_cli";
  std::filesystem::create_directories(dir);
  return dir / name;
}
void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }
}  // namespace

TEST(Cli, FleaPlanPrintsVerifiedJson) {
  auto env = temp("square.json");
  write(env, R"({"start": [0, 0], "goal": [6, 0], "polygons": [[[2, -1], [4, -1], [4, 1], [2, 1]]]})");
  auto svg = temp("square.svg");
  CliResult r = run_cli("flea plan " + env.string() + " --lmax 1 --json --svg " + svg.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = footlab::support::parse_json(r.out, "stdout");
  EXPECT_TRUE(j["verified"].get<bool>());
  EXPECT_EQ(j["jumps"].front(), footlab::support::Json::array({0.0, 0.0}));
  EXPECT_GE(j["jump_count"].get<int>(), 7);
  EXPECT_TRUE(std::filesystem::exists(svg));
}

TEST(Cli, MalformedEnvironmentExitsWithTwoNamingTheField) {
  auto env = temp("overlap.json");
  write(env, R"({"start": [0, 0], "goal": [9, 0], "polygons": [[[2, 2], [3, 2], [3, 3]], [[2.5, 2.2], [4, 2.2], [4, 4]]]})");
  CliResult r = run_cli("flea plan " + env.string() + " --lmax 1");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
  EXPECT_EQ(r.err.rfind("footlab: error: " + env.string() + ": polygons[1]", 0), 0u) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  auto good = temp("good.json");
  write(good, R"({"start": [0, 0], "goal": [6, 0], "polygons": []})");
  CliResult bad_lmax = run_cli("flea plan " + good.string() + " --lmax 0");
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(bad_lmax)) << bad_lmax.err;
  EXPECT_NE(bad_lmax.err.find("--lmax"), std::string::npos) << bad_lmax.err;
}

TEST(Cli, PhiRandomAndConvertRoundTrip) {
  for (std::string kind : {"steps", "path"}) {
    auto env = temp(kind + "_env.json"), file = temp(kind + ".json");
    CliResult g = run_cli("phi random --kind " + kind + " --seed 5 --env-out " + env.string() + " --out " + file.string());
    ASSERT_EQ(g.exit_code, 0) << g.err;
    CliResult c = run_cli("phi convert " + file.string() + " --env " + env.string() + " --json");
    ASSERT_EQ(c.exit_code, 0) << c.err;
    auto j = footlab::support::parse_json(c.out, "stdout");
    EXPECT_TRUE(j["verified"].get<bool>());
    EXPECT_EQ(j["direction"], kind == "steps" ? "steps_to_path" : "path_to_steps");
  }
}
