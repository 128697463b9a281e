// A sweep under `mpirun --oversubscribe -np 3` (rank 0 hands out the runs, ranks 1-2 compute)
// gives the same runs and a byte-identical summary as a one-process sweep, and resumes a
// half-finished log; an offline build (`swept build`) on 3 ranks gives the one-process volumes.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "experiments/sweep.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/rng.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"
#include "tests/experiments/mpirun.hpp"

namespace fs = std::filesystem;
using footlab::support::Json;
using footlab::testing::mpirun;

namespace {

const char* kConfig =
    "experiment: bounds.covering\nseeds: 2\ngrid:\n  lambda_max: [2.0943951023931957, 2.617993877991494]\n"
    "  points: [1000, 100000, 10000000]\n  variant: [proof, printed]\n";

std::map<std::string, Json> metrics_by_key(const fs::path& dir) {
  std::map<std::string, Json> out;
  for (const auto& r : footlab::experiments::read_runs(dir)) out[r["key"]] = r["metrics"];
  return out;
}

}  // namespace

TEST(MpiSweep, ThreeRanksGiveTheOneProcessResult) {
  const fs::path dir = footlab::testing::fresh_dir("mpi-three");
  footlab::support::write_file_atomic(dir / "config.yaml", kConfig);
  const std::string config = (dir / "config.yaml").string();
  const auto serial = footlab::testing::run_cli("sweep " + config + " --out " + (dir / "serial").string() + " --quiet");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(mpirun(3, "sweep " + config + " --out " + (dir / "mpi").string() + " --quiet"), 0);
  EXPECT_EQ(metrics_by_key(dir / "mpi").size(), 24u);
  EXPECT_EQ(metrics_by_key(dir / "mpi"), metrics_by_key(dir / "serial"));
  EXPECT_EQ(footlab::support::read_file(dir / "mpi" / "summary.csv"), footlab::support::read_file(dir / "serial" / "summary.csv"));
  fs::remove_all(dir);
}

TEST(MpiSweep, ResumesAHalfFinishedLogAndRefusesToOverwrite) {
  const fs::path dir = footlab::testing::fresh_dir("mpi-resume");
  footlab::support::write_file_atomic(dir / "config.yaml", kConfig);
  const std::string config = (dir / "config.yaml").string();
  ASSERT_EQ(footlab::testing::run_cli("sweep " + config + " --out " + (dir / "serial").string() + " --quiet").exit_code, 0);
  // Half of the serial log, as a killed job would leave it, with a torn last line.
  const std::string log = footlab::support::read_file(dir / "serial" / "runs.jsonl");
  std::size_t cut = 0;
  for (int lines = 0; lines < 12; ++lines) cut = log.find('\n', cut) + 1;
  fs::create_directories(dir / "mpi");
  footlab::support::write_file_atomic(dir / "mpi" / "runs.jsonl", log.substr(0, cut) + log.substr(cut, 20));
  EXPECT_EQ(mpirun(3, "sweep " + config + " --out " + (dir / "mpi").string() + " --quiet"), 2);  // no --resume
  ASSERT_EQ(mpirun(3, "sweep " + config + " --out " + (dir / "mpi").string() + " --quiet --resume"), 0);
  EXPECT_EQ(footlab::experiments::read_runs(dir / "mpi").size(), 24u);
  EXPECT_EQ(metrics_by_key(dir / "mpi"), metrics_by_key(dir / "serial"));
  EXPECT_EQ(footlab::support::read_file(dir / "mpi" / "summary.csv"), footlab::support::read_file(dir / "serial" / "summary.csv"));
  ASSERT_EQ(mpirun(1, "sweep " + config + " --out " + (dir / "one").string() + " --quiet"), 0);  // one rank: the plain sweep
  EXPECT_EQ(footlab::support::read_file(dir / "one" / "summary.csv"), footlab::support::read_file(dir / "serial" / "summary.csv"));
  fs::remove_all(dir);
}

TEST(MpiSweptBuild, ThreeRanksBuildTheVolumesOfOneProcess) {
  const fs::path dir = footlab::testing::fresh_dir("mpi-swept");
  footlab::support::write_file_atomic(dir / "model.json",
                                      "{\"left\": [[-0.2, -0.27, -15], [-0.15, -0.27, -15], [-0.1, -0.27, -15], [0.0, -0.22, 0]]}");
  const std::string build = "swept build --model " + (dir / "model.json").string() + " --samples 400 --no-mesh --json -o ";
  const auto serial = footlab::testing::run_cli(build + (dir / "serial.bin").string() + " --jobs 1");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(mpirun(3, build + (dir / "mpi.bin").string()), 0);
  using footlab::planners::discrete::SweptVolumes;
  const SweptVolumes a = SweptVolumes::load(dir / "serial.bin"), b = SweptVolumes::load(dir / "mpi.bin");
  ASSERT_EQ(a.size(), 4u);
  ASSERT_EQ(b.size(), a.size());
  footlab::support::Rng rng(5);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(b.transition(i).x, a.transition(i).x);
    EXPECT_EQ(b.volume(i).approximation.data().leaf_count(), a.volume(i).approximation.data().leaf_count());
    const auto box = a.bounds(i);
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector3d p(rng.uniform(box.lo.x(), box.hi.x()), rng.uniform(box.lo.y(), box.hi.y()),
                              rng.uniform(box.lo.z(), box.hi.z()));
      ASSERT_EQ(b.value(i, p), a.value(i, p)) << "volume " << i;
    }
  }
  fs::remove_all(dir);
}
