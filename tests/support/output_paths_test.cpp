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
  EXPECT_NO_THROW(ensure_outputs_writable({{"-o", "plan.json"}, {"--svg", ""}, {"--traj", "t.csv"}, {"--svg2", ""}}));
}

TEST(OutputPaths, TheLaterOfTwoOutputsOnOnePathIsNamed) {
  try {
    ensure_outputs_writable({{"-o", "run.json"}, {"--traj", "run.csv"}, {"--traj's TRAJ.json", beside("run.csv", ".json")}});
    FAIL() << "run.json written twice";
  } catch (const footlab::InputError& e) {
    EXPECT_EQ(e.where(), "--traj's TRAJ.json");
    EXPECT_NE(std::string(e.what()).find("-o"), std::string::npos);
  }
}

TEST(OutputPaths, SpellingsOfOnePathAreOnePath) {
  const fs::path dir = footlab::testing::fresh_dir("output-paths");
  fs::create_directory(dir / "sub");
  EXPECT_THROW(ensure_outputs_writable({{"-o", dir / "a.json"}, {"--svg", dir / "sub" / ".." / "a.json"}}), footlab::InputError);
  EXPECT_THROW(ensure_outputs_writable({{"-o", dir / "a.json"}, {"--svg", dir / "." / "a.json"}}), footlab::InputError);
  // A symbolic link to the folder, and a hard link to an existing file.
  fs::create_directory_symlink(dir, dir.string() + "-link");
  EXPECT_THROW(ensure_outputs_writable({{"-o", dir / "a.json"}, {"--svg", fs::path(dir.string() + "-link") / "a.json"}}),
               footlab::InputError);
  write_file_atomic(dir / "b.json", "{}");
  fs::create_hard_link(dir / "b.json", dir / "c.json");
  EXPECT_THROW(ensure_outputs_writable({{"-o", dir / "b.json"}, {"--svg", dir / "c.json"}}), footlab::InputError);
  EXPECT_NO_THROW(ensure_outputs_writable({{"-o", dir / "b.json"}, {"--svg", dir / "d.json"}}));
  fs::remove(dir.string() + "-link");
  fs::remove_all(dir);
}

TEST(OutputPaths, AnOutputInAFolderThatDoesNotExistIsNamed) {
  const fs::path dir = footlab::testing::fresh_dir("output-folders");
  try {
    ensure_outputs_writable({{"-o", dir / "plan.json"}, {"--traj", dir / "missing" / "TRAJ.csv"}});
    FAIL() << "a folder that does not exist";
  } catch (const footlab::InputError& e) {
    EXPECT_EQ(e.where(), "--traj");
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(ensure_outputs_writable({{"-o", "plan.json"}, {"--traj", dir / "TRAJ.csv"}}));  // "." and dir exist
  fs::remove_all(dir);
}

TEST(OutputPaths, PlanDiscreteWritesNothingWhenAnOutputsFolderIsMissing) {
  const fs::path dir = footlab::testing::fresh_dir("output-folders-cli");
  const fs::path env = fs::path(FOOTLAB_SOURCE_DIR) / "examples" / "cable-10cm.json";
  const auto r = footlab::testing::run_cli("plan discrete " + env.string() + " -o " + (dir / "plan.json").string() +
                                           " --traj " + (dir / "missing" / "TRAJ.csv").string());
  EXPECT_TRUE(footlab::testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find("--traj"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "plan.json"));
  fs::remove_all(dir);
}
