// The same seed gives the same results whatever the thread count: `footlab reproduce` on a
// handful of claims with --jobs 1 and --jobs 3 writes the same verdicts, the same measured
// values and the same CSV artifacts (timings aside).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"
#include "tests/experiments/claims_json.hpp"

namespace fs = std::filesystem;
using footlab::support::Json;

namespace {

// Claims that parallelise over items (for_each_item, parallel_for) and run in seconds.
const char* kClaims[] = {"thm-4.3.1-empirical", "flea-greedy", "thm-2.3.3", "transition-model", "eq-4.23"};

fs::path reproduce(int jobs) {
  const fs::path out = fs::temp_directory_path() / ("footlab-determinism-" + std::to_string(::getpid()) + "-" + std::to_string(jobs));
  fs::remove_all(out);
  std::string args = "reproduce --scale quick --seed 7 --jobs " + std::to_string(jobs) + " --out " + out.string();
  for (const char* id : kClaims) args += std::string(" --only ") + id;
  const auto r = footlab::testing::run_cli(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return out;
}

}  // namespace

TEST(Determinism, ReproduceGivesTheSameResultsOnOneAndThreeThreads) {
  const fs::path one = reproduce(1), three = reproduce(3);
  footlab::testing::expect_same_claims(one, three, std::size(kClaims));
  fs::remove_all(one);
  fs::remove_all(three);
}
