// `footlab reproduce` and `footlab feasibility build` under `mpirun --oversubscribe -np 3`: every
// rank runs the program, the independent items are shared over the ranks, and the results are
// those of one process (timings aside).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "support/files.hpp"
#include "tests/cli_runner.hpp"
#include "tests/experiments/claims_json.hpp"
#include "tests/experiments/mpirun.hpp"

namespace fs = std::filesystem;
using footlab::testing::mpirun;

namespace {

// The worker ranks' scratch folders in the temporary directory `tmp` (TMPDIR of the job: the
// tests run side by side, and an aborted job leaves its ranks' folders).
std::set<fs::path> scratch_folders(const fs::path& tmp) {
  std::set<fs::path> found;
  for (const auto& entry : fs::directory_iterator(tmp))
    if (entry.path().filename().string().rfind("footlab-reproduce-rank", 0) == 0) found.insert(entry.path());
  return found;
}

}  // namespace

TEST(MpiReproduce, ThreeRanksGiveTheClaimsOfOneProcess) {
  // Two claims whose machines are shared items (support::map_items) and one without any.
  const char* claims[] = {"thm-2.3.2", "thm-2.2.2", "thm-2.3.3"};
  const fs::path dir = footlab::testing::fresh_dir("mpi-reproduce");
  std::string args = "reproduce --scale quick --seed 7 --quiet";
  for (const char* id : claims) args += std::string(" --only ") + id;
  const auto serial = footlab::testing::run_cli(args + " --jobs 2 --out " + (dir / "serial").string());
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  fs::create_directories(dir / "tmp");
  ASSERT_EQ(mpirun(3, args + " --jobs 1 --out " + (dir / "mpi").string(), "TMPDIR=" + (dir / "tmp").string()), 0);
  footlab::testing::expect_same_claims(dir / "serial", dir / "mpi", std::size(claims));
  EXPECT_TRUE(scratch_folders(dir / "tmp").empty()) << "a worker rank left its scratch folder";
  fs::remove_all(dir);
}

TEST(MpiFeasibilityBuild, ThreeRanksBuildTheApproximationOfOneProcessAndResume) {
  const fs::path dir = footlab::testing::fresh_dir("mpi-feasibility");
  const std::string build = "feasibility build --samples 240 --json -o ";
  const auto serial = footlab::testing::run_cli(build + (dir / "serial.bin").string() + " --jobs 1 --no-journal");
  ASSERT_EQ(serial.exit_code, 0) << serial.err;
  ASSERT_EQ(mpirun(3, build + (dir / "mpi.bin").string()), 0);
  const std::string one = footlab::support::read_file(dir / "serial.bin");
  EXPECT_EQ(footlab::support::read_file(dir / "mpi.bin"), one);
  // A killed MPI build: its journal cut to half; the rerun under mpirun replays it.
  const fs::path journal = dir / "mpi.bin.journal";
  ASSERT_TRUE(fs::exists(journal));
  fs::resize_file(journal, fs::file_size(journal) / 2);
  fs::remove(dir / "mpi.bin");
  ASSERT_EQ(mpirun(3, build + (dir / "mpi.bin").string()), 0);
  EXPECT_EQ(footlab::support::read_file(dir / "mpi.bin"), one);
  fs::remove_all(dir);
}

TEST(MpiReproduce, RanksThatRunDifferentClaimsStopTheJob) {
  // MPMD launch: rank 0 runs one claim, ranks 1-2 another; the first shared items differ.
  const fs::path dir = footlab::testing::fresh_dir("mpi-disagree");
  const std::string out = " --quiet --jobs 1 --out " + (dir / "report").string();
  fs::create_directories(dir / "tmp");
  EXPECT_EQ(mpirun(1, "reproduce --only thm-2.3.2" + out + " : -np 2 " + FOOTLAB_CLI + " reproduce --only thm-2.2.2" + out,
                   "TMPDIR=" + (dir / "tmp").string()),
            2);
  EXPECT_FALSE(fs::exists(dir / "report" / "claims.json"));
  fs::remove_all(dir);
}
