// Every command that writes more than one file refuses two outputs on one path (side files
// included) with one line and exit 2, and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>

#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using footlab::testing::fresh_dir;
using footlab::testing::is_one_line_input_error;
using footlab::testing::run_cli;

namespace {

const std::string kExamples = std::string(FOOTLAB_SOURCE_DIR) + "/examples/";

std::size_t files_in(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}));
}

// Runs `arguments` in an empty folder `dir` that holds `inputs` files; expects the refusal and
// no new file.
void expect_refused(const fs::path& dir, const std::string& arguments, std::size_t inputs = 0) {
  const auto r = run_cli(arguments);
  EXPECT_TRUE(is_one_line_input_error(r)) << arguments << "\n" << r.err << r.out;
  EXPECT_NE(r.err.find("two outputs on one path"), std::string::npos) << r.err;
  EXPECT_EQ(files_in(dir), inputs) << arguments;
  fs::remove_all(dir);
}

}  // namespace

TEST(DistinctOutputs, PlanDiscreteRefusesThePlanUnderTheTrajectorysJson) {
  const fs::path d = fresh_dir("outputs-discrete");
  // TRAJ.json beside run.csv is run.json, the plan's file.
  expect_refused(d, "plan discrete " + kExamples + "room.json -o " + (d / "run.json").string() + " --traj " +
                        (d / "run.csv").string());
}

TEST(DistinctOutputs, PlanDiscreteComparesSpellingsOfOnePath) {
  const fs::path d = fresh_dir("outputs-discrete-spelling");
  expect_refused(d, "plan discrete " + kExamples + "room.json -o " + (d / "plan.svg").string() + " --svg " +
                        (d / "." / "plan.svg").string());
}

TEST(DistinctOutputs, PlanContinuous) {
  const fs::path d = fresh_dir("outputs-continuous");
  expect_refused(d, "plan continuous " + kExamples + "room.json -o " + (d / "plan.csv").string() + " --traj " +
                        (d / "plan.csv").string());
}

TEST(DistinctOutputs, Replan) {
  const fs::path d = fresh_dir("outputs-replan");
  // RUN.json beside RUN.csv is the --html file.
  expect_refused(d, "replan " + kExamples + "replan-bar.json -o " + (d / "run.csv").string() + " --html " +
                        (d / "run.json").string());
}

TEST(DistinctOutputs, WpgSequenceRefusesACsvThatIsItsOwnJson) {
  const fs::path d = fresh_dir("outputs-sequence");
  expect_refused(d, "wpg sequence " + kExamples + "walk.json -o " + (d / "walk.json").string());
}

TEST(DistinctOutputs, WpgPreview) {
  const fs::path d = fresh_dir("outputs-preview");
  // --plot's x figure (FIG_x.svg) lands on the trajectory.
  expect_refused(d, "wpg preview " + kExamples + "walk.json -o " + (d / "fig_x.svg").string() + " --plot " +
                        (d / "fig.svg").string());
}

TEST(DistinctOutputs, FeasibilityBuild) {
  const fs::path d = fresh_dir("outputs-feas-build");
  expect_refused(d, "feasibility build --samples 100 -o " + (d / "f.bin").string() + " --journal " + (d / "f.bin").string());
}

TEST(DistinctOutputs, FeasibilityRegion) {
  const fs::path d = fresh_dir("outputs-feas-region");
  expect_refused(d, "feasibility region " + (d / "missing.bin").string() + " -o " + (d / "r.svg").string() + " --figure " +
                        (d / "r.svg").string());
}

TEST(DistinctOutputs, FeasibilitySteer) {
  const fs::path d = fresh_dir("outputs-feas-steer");
  expect_refused(d, "feasibility steer " + (d / "missing.json").string() + " --approximation " +
                        (d / "missing.bin").string() + " -o " + (d / "walk.json").string());
}

TEST(DistinctOutputs, ApproxRenderOfAThreeDimensionalApproximation) {
  const fs::path d = fresh_dir("outputs-approx-render");
  const std::string bin = (d / "a.bin").string();
  ASSERT_EQ(run_cli("approx build --function 'x1+x2+x3-1' --box 0,1,0,1,0,1 --samples 200 -o " + bin).exit_code, 0);
  // The mesh's default name (the figure's with .obj) is the figure itself.
  expect_refused(d, "approx render " + bin + " -o " + (d / "a.obj").string(), 1);
}

TEST(DistinctOutputs, PhiRandom) {
  const fs::path d = fresh_dir("outputs-phi-random");
  expect_refused(d, "phi random --kind steps --env-out " + (d / "x.json").string() + " --out " + (d / "x.json").string());
}
