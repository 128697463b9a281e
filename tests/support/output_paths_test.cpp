#include <gtest/gtest.h>

#include <filesystem>

#include "support/error.hpp"
#include "support/files.hpp"
#include "support/output_paths.hpp"
#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using namespace footlab::support;

TEST(OutputPaths, BesideSwapsTheExtension) {
  EXPECT_EQ(beside("out/run.csv", ".json"), fs::path("out/run.json"));
  EXPECT_EQ(beside("run", ".json"), fs::path("run.json"));
  EXPECT_TRUE(beside("", ".json").empty());
}

TEST(OutputPaths, DistinctOutputsAndAbsentFlagsPass) {
  EXPECT_NO_THROW(ensure_distinct_outputs({{"-o", "plan.json"}, {"--svg", ""}, {"--traj", "t.csv"}, {"--svg2", ""}}));
}

TEST(OutputPaths, TheLaterOfTwoOutputsOnOnePathIsNamed) {
  try {
    ensure_distinct_outputs({{"-o", "run.json"}, {"--traj", "run.csv"}, {"--traj's TRAJ.json", beside("run.csv", ".json")}});
    FAIL() << "run.json written twice";
  } catch (const footlab::InputError& e) {
    EXPECT_EQ(e.where(), "--traj's TRAJ.json");
    EXPECT_NE(std::string(e.what()).find("-o"), std::string::npos);
  }
}

TEST(OutputPaths, SpellingsOfOnePathAreOnePath) {
  const fs::path dir = footlab::testing::fresh_dir("output-paths");
  EXPECT_THROW(ensure_distinct_outputs({{"-o", dir / "a.json"}, {"--svg", dir / "sub" / ".." / "a.json"}}), footlab::InputError);
  EXPECT_THROW(ensure_distinct_outputs({{"-o", dir / "a.json"}, {"--svg", dir / "." / "a.json"}}), footlab::InputError);
  // A symbolic link to the folder, and a hard link to an existing file.
  fs::create_directory_symlink(dir, dir.string() + "-link");
  EXPECT_THROW(ensure_distinct_outputs({{"-o", dir / "a.json"}, {"--svg", fs::path(dir.string() + "-link") / "a.json"}}),
               footlab::InputError);
  write_file_atomic(dir / "b.json", "{}");
  fs::create_hard_link(dir / "b.json", dir / "c.json");
  EXPECT_THROW(ensure_distinct_outputs({{"-o", dir / "b.json"}, {"--svg", dir / "c.json"}}), footlab::InputError);
  EXPECT_NO_THROW(ensure_distinct_outputs({{"-o", dir / "b.json"}, {"--svg", dir / "d.json"}}));
  fs::remove(dir.string() + "-link");
  fs::remove_all(dir);
}
