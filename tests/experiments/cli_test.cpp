#include <gtest/gtest.h>

#include <filesystem>

#include "experiments/catalog.hpp"
#include "support/files.hpp"
#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using footlab::testing::is_one_line_input_error;
using footlab::testing::run_cli;

namespace {
fs::path temp(const std::string& name) {
  return fs::temp_directory_path() / ("footlab-cli-test-" + std::to_string(::getpid()) + "-" + name);
}
}  // namespace

TEST(Cli, HelpOnEveryLevelExitsZero) {
  for (const char* args : {"--help", "reproduce --help", "sweep --help", "sweep merge --help"}) {
    const auto r = run_cli(args);
    EXPECT_EQ(r.exit_code, 0) << args;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << args;
  }
}

TEST(Cli, UnknownCommandsAndFlagsAreOneLineErrors) {
  for (const char* args : {"", "no-such-module", "reproduce --scale huge", "reproduce --jobs 0",
                           "reproduce --only no-such-claim", "sweep --shard 3/2 x.yaml", "reproduce --frobnicate"}) {
    const auto r = run_cli(args);
    EXPECT_TRUE(is_one_line_input_error(r)) << "'" << args << "' gave exit " << r.exit_code << ": " << r.err;
  }
}

TEST(Cli, BadConfigFilesNameTheFileAndWriteNothing) {
  const fs::path missing = temp("missing.yaml");
  auto r = run_cli("sweep " + missing.string() + " --out " + temp("out1").string());
  EXPECT_TRUE(is_one_line_input_error(r)) << r.err;
  EXPECT_EQ(r.err, "footlab: error: " + missing.string() + ": no such file\n");
  EXPECT_FALSE(fs::exists(temp("out1")));

  const fs::path bad = temp("bad.yaml");
  footlab::support::write_file_atomic(bad, "experiment: [unclosed\n");
  r = run_cli("sweep " + bad.string() + " --out " + temp("out2").string());
  EXPECT_TRUE(is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find(bad.string() + ": malformed YAML"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(temp("out2")));

  const fs::path unknown = temp("unknown.yaml");
  footlab::support::write_file_atomic(unknown, "experiment: no.such.experiment\n");
  r = run_cli("sweep " + unknown.string() + " --out " + temp("out3").string());
  EXPECT_TRUE(is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find(unknown.string() + ": experiment: unknown experiment"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(temp("out3")));
  fs::remove(bad);
  fs::remove(unknown);
}

TEST(Cli, ListShowsEveryRegisteredClaim) {
  const auto r = run_cli("reproduce --list");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const auto& c : footlab::experiments::all_claims()) EXPECT_NE(r.out.find(c.id + "\t"), std::string::npos) << c.id;
}
