// The CLI verbs end to end: flea plan (text, --json, --svg), phi random + convert, and errors.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "support/json.hpp"

namespace {
struct CliRun {
  int code;
  std::string out;
};
CliRun run(const std::string& args) {
  std::string cmd = std::string(FOOTLAB_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  while (size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  int status = pclose(pipe);
  return {WEXITSTATUS(status), out};
}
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
  CliRun r = run("flea plan " + env.string() + " --lmax 1 --json --svg " + svg.string());
  ASSERT_EQ(r.code, 0) << r.out;
  auto j = footlab::support::parse_json(r.out, "stdout");
  EXPECT_TRUE(j["verified"].get<bool>());
  EXPECT_EQ(j["jumps"].front(), footlab::support::Json::array({0.0, 0.0}));
  EXPECT_GE(j["jump_count"].get<int>(), 7);
  EXPECT_TRUE(std::filesystem::exists(svg));
}

TEST(Cli, MalformedEnvironmentExitsWithTwoNamingTheField) {
  auto env = temp("overlap.json");
  write(env, R"({"start": [0, 0], "goal": [9, 0], "polygons": [[[2, 2], [3, 2], [3, 3]], [[2.5, 2.2], [4, 2.2], [4, 4]]]})");
  CliRun r = run("flea plan " + env.string() + " --lmax 1");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("footlab: error: " + env.string() + ": polygons[1]"), std::string::npos) << r.out;
  CliRun bad_lmax = run("flea plan " + env.string() + " --lmax 0");
  EXPECT_EQ(bad_lmax.code, 2);
}

TEST(Cli, PhiRandomAndConvertRoundTrip) {
  for (std::string kind : {"steps", "path"}) {
    auto env = temp(kind + "_env.json"), file = temp(kind + ".json");
    CliRun g = run("phi random --kind " + kind + " --seed 5 --env-out " + env.string() + " --out " + file.string());
    ASSERT_EQ(g.code, 0) << g.out;
    CliRun c = run("phi convert " + file.string() + " --env " + env.string() + " --json");
    ASSERT_EQ(c.code, 0) << c.out;
    auto j = footlab::support::parse_json(c.out, "stdout");
    EXPECT_TRUE(j["verified"].get<bool>());
    EXPECT_EQ(j["direction"], kind == "steps" ? "steps_to_path" : "path_to_steps");
  }
}
