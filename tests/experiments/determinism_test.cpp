// The same seed gives the same results whatever the thread count: `footlab reproduce` on a
// handful of claims with --jobs 1 and --jobs 3 writes the same verdicts, the same measured
// values (timings aside) and byte-identical CSV artifacts.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <regex>

#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace fs = std::filesystem;
using footlab::support::Json;

namespace {

// Claims that parallelise over items (for_each_item, parallel_for) and run in seconds.
const char* kClaims[] = {"thm-4.3.1-empirical", "flea-greedy", "thm-2.3.3", "transition-model", "eq-4.23"};

bool is_timing(const std::string& key) {
  static const std::regex timing(R"((^|_)(seconds|ns|time|wall|cpu)(_|$)|seconds|^ns_|_ns$)");
  return std::regex_search(key, timing);
}

// `measured` without the keys that hold timings.
Json without_timings(const Json& j) {
  if (j.is_object()) {
    Json out = Json::object();
    for (auto it = j.begin(); it != j.end(); ++it)
      if (!is_timing(it.key())) out[it.key()] = without_timings(it.value());
    return out;
  }
  if (j.is_array()) {
    Json out = Json::array();
    for (const auto& x : j) out.push_back(without_timings(x));
    return out;
  }
  return j;
}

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
  const Json a = Json::parse(footlab::support::read_file(one / "claims.json"));
  const Json b = Json::parse(footlab::support::read_file(three / "claims.json"));
  ASSERT_EQ(a["claims"].size(), std::size(kClaims));
  ASSERT_EQ(b["claims"].size(), std::size(kClaims));
  for (std::size_t i = 0; i < a["claims"].size(); ++i) {
    const Json& x = a["claims"][i];
    const Json& y = b["claims"][i];
    const std::string id = x["id"];
    ASSERT_EQ(id, y["id"].get<std::string>());
    EXPECT_EQ(x["verdict"], y["verdict"]) << id;
    EXPECT_EQ(without_timings(x["measured"]), without_timings(y["measured"])) << id;
    std::size_t csvs = 0;
    for (const auto& artifact : x["artifacts"]) {
      const std::string name = artifact;
      if (fs::path(name).extension() != ".csv") continue;
      ++csvs;
      EXPECT_EQ(footlab::support::read_file(one / id / name), footlab::support::read_file(three / id / name)) << id << "/" << name;
    }
    EXPECT_GT(csvs + without_timings(x["measured"]).size(), 0u) << id << ": nothing to compare";
  }
  fs::remove_all(one);
  fs::remove_all(three);
}
