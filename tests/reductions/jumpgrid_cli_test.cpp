// The jumpgrid and reduce 3sat-jumpgrid commands through the footlab binary.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace footlab {
namespace {

using testing::run_cli;

std::filesystem::path temp_file(const std::string& name, const std::string& content) {
  const auto path = std::filesystem::temp_directory_path() / ("footlab-jumpgrid-" + std::to_string(::getpid()) + "-" + name);
  std::ofstream(path) << content;
  return path;
}

TEST(JumpgridCli, SolveJson) {
  const auto instance = temp_file("ok.json", R"({"start": [0, 0], "goal": [9, 0],
      "polygons": [[[3, -1], [5, -1], [5, 1], [3, 1]]]})");
  const auto r = run_cli("jumpgrid solve " + instance.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = support::Json::parse(r.out);
  EXPECT_EQ(doc["jumps"], 3);
  EXPECT_EQ(doc["path"].size(), 4u);
}

TEST(JumpgridCli, BadInstancesExitWithCode2) {
  const std::vector<std::string> bad = {
      R"({"start": [0, 0], "goal": [9, 0], "polygons": [[[0, 0], [1, 0], [1, 1]]]})",              // start blocked
      R"({"start": [0, 0], "goal": [9, 0], "polygons": [[[2, 2], [4, 2], [4, 4]], [[4, 4], [6, 4], [6, 6]]]})",  // touching
      R"({"start": [0, 0], "goal": [99999999999999999999, 0], "polygons": []})",                   // > 64 bits
      R"({"start": [0, 0], "goal": [9, 0]})",                                                     // missing field
      R"({"start": [0, 0], "goal": [9, 0], "polygons": [[[2, 2], [4, 4], [4, 2], [2, 4]]]})",     // bow tie
      "not json",
  };
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const auto instance = temp_file("bad" + std::to_string(i) + ".json", bad[i]);
    const auto r = run_cli("jumpgrid solve " + instance.string());
    EXPECT_TRUE(testing::is_one_line_input_error(r)) << bad[i] << "\n" << r.exit_code << " " << r.err;
  }
}

TEST(JumpgridCli, MalformedDimacsExitsWithCode2) {
  const auto cnf = temp_file("bad.cnf", "p cnf 3 1\n1 2 0\n");
  const auto out = std::filesystem::temp_directory_path() / "footlab-jumpgrid-never.json";
  const auto r = run_cli("reduce 3sat-jumpgrid " + cnf.string() + " -o " + out.string());
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

TEST(JumpgridCli, ReduceSolveDecode) {
  const auto cnf = temp_file("sat.cnf", "p cnf 3 2\n1 2 3 0\n-1 -2 3 0\n");
  const auto instance = std::filesystem::temp_directory_path() / ("footlab-jumpgrid-" + std::to_string(::getpid()) + "-inst.json");
  const auto path = std::filesystem::temp_directory_path() / ("footlab-jumpgrid-" + std::to_string(::getpid()) + "-path.json");
  const auto svg = std::filesystem::temp_directory_path() / ("footlab-jumpgrid-" + std::to_string(::getpid()) + "-fig.svg");
  ASSERT_EQ(run_cli("reduce 3sat-jumpgrid " + cnf.string() + " -o " + instance.string()).exit_code, 0);
  ASSERT_EQ(run_cli("jumpgrid solve " + instance.string() + " --path " + path.string()).exit_code, 0);
  const auto decode = run_cli("jumpgrid decode " + instance.string() + " --path " + path.string() + " --json");
  ASSERT_EQ(decode.exit_code, 0) << decode.err;
  const auto doc = support::Json::parse(decode.out);
  EXPECT_EQ(doc["decoded"], true);
  EXPECT_EQ(doc["satisfies"], true);
  EXPECT_EQ(doc["jumps"], doc["ref"]);
  const auto render = run_cli("jumpgrid render " + instance.string() + " --path " + path.string() + " -o " + svg.string());
  ASSERT_EQ(render.exit_code, 0) << render.err;
  EXPECT_GT(std::filesystem::file_size(svg), 1000u);
  std::filesystem::remove(svg);
  const auto sieves = run_cli("jumpgrid render " + instance.string() + " --path " + path.string() + " --sieves -o " + svg.string());
  ASSERT_EQ(sieves.exit_code, 0) << sieves.err;
  EXPECT_GT(std::filesystem::file_size(svg), 1000u);
}

// k = 8: a polynomial number of strips, but a box beyond 2^64 points, reported as such.
TEST(JumpgridCli, HugeReductionBoxIsReportedAndRefusedBySolve) {
  const auto cnf = temp_file("k8.cnf", "p cnf 8 2\n1 -4 8 0\n-2 5 7 0\n");
  const auto instance = std::filesystem::temp_directory_path() / ("footlab-jumpgrid-" + std::to_string(::getpid()) + "-k8.json");
  const auto reduce = run_cli("reduce 3sat-jumpgrid " + cnf.string() + " -o " + instance.string() + " --json");
  ASSERT_EQ(reduce.exit_code, 0) << reduce.err;
  EXPECT_EQ(support::Json::parse(reduce.out)["box_cells"], "more than 2^64");
  const auto solve = run_cli("jumpgrid solve " + instance.string());
  EXPECT_TRUE(testing::is_one_line_input_error(solve)) << solve.err;
  EXPECT_NE(solve.err.find("more than 2^64 lattice points"), std::string::npos) << solve.err;
}

TEST(JumpgridCli, SieveViewNeedsAReductionInstance) {
  const auto instance = temp_file("plain.json", R"({"start": [0, 0], "goal": [4, 0], "polygons": []})");
  const auto out = std::filesystem::temp_directory_path() / "footlab-jumpgrid-never.svg";
  const auto r = run_cli("jumpgrid render " + instance.string() + " --sieves -o " + out.string());
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find(instance.string()), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

}  // namespace
}  // namespace footlab
