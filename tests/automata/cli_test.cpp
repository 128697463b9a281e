#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::automata {
namespace {

std::string write_temp(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("footlab-automata-" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(Cli, ReachPrintsAReplayedWitness) {
  const std::string m = write_temp("m.json", R"({"states": ["q0", "q1"], "transitions": [["q0", "-3", "12", "q1"], ["q1", 1, 0, "q1"]]})");
  const auto r = testing::run_cli("2cm reach " + m + " --from q0,0,0 --to q1,1000000000000000000000,12 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::Json::parse(r.out);
  EXPECT_TRUE(doc["reachable"].get<bool>());
  EXPECT_EQ(doc["engine"], "smt");
  EXPECT_TRUE(doc["witness"].is_object());
  EXPECT_TRUE(doc.contains("seconds"));
  const std::string w = write_temp("w.json", r.out);
  const auto c = testing::run_cli("2cm check " + m + " --from q0,0,0 --to q1,1000000000000000000000,12 --witness " + w + " --json");
  ASSERT_EQ(c.exit_code, 0) << c.err;
  EXPECT_TRUE(support::Json::parse(c.out)["valid"].get<bool>());
  const auto wrong = testing::run_cli("2cm check " + m + " --from q0,0,0 --to q1,1000000000000000000001,12 --witness " + w + " --json");
  EXPECT_FALSE(support::Json::parse(wrong.out)["valid"].get<bool>());
}

TEST(Cli, MalformedInputsExitWithCode2AndTheJsonPath) {
  const std::string bad = write_temp("bad.json", R"({"states": ["q0"], "transitions": [["q0", "1x", 0, "q0"]]})");
  const auto r = testing::run_cli("2cm reach " + bad + " --from q0,0,0 --to q0,1,0");
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find("transitions[0][1]"), std::string::npos) << r.err;
  const std::string m = write_temp("ok.json", R"({"states": ["q0"], "transitions": []})");
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm reach " + m + " --from q9,0,0 --to q0,1,0")));
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm reach " + m + " --from q0,0,0 --to q0,1,0 --engine dfs")));
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("reduce subset-sum --items 1,x --target 3")));
  EXPECT_TRUE(testing::is_one_line_input_error(testing::run_cli("2cm from-steps " + m + " --resolution 0.1")));
}

TEST(Cli, SubsetSumReductionAndFromSteps) {
  const auto r = testing::run_cli("reduce subset-sum --items 3,5,9,14 --target 23 --solve --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::Json::parse(r.out);
  EXPECT_TRUE(doc["reachable"].get<bool>());
  EXPECT_EQ(doc["to"], support::Json::array({"q4", "23", "0"}));
  const auto no = testing::run_cli("reduce subset-sum --items 3,5,9,14 --target 2 --solve --json");
  EXPECT_FALSE(support::Json::parse(no.out)["reachable"].get<bool>());

  const std::string steps = write_temp("steps.json", R"({"postures": {"P": {"u": 0, "v": -0.2, "psi": "0"}},
      "sequences": [{"from": "P", "to": "P", "x": 1, "y": 0, "theta": "0"}, {"from": "P", "to": "P", "x": 0, "y": 0, "theta": "1/2"}]})");
  const std::string out = (std::filesystem::temp_directory_path() / "footlab-automata-steps-machine.json").string();
  const auto s = testing::run_cli("2cm from-steps " + steps + " --resolution 0.5 -o " + out + " --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  EXPECT_EQ(support::Json::parse(s.out)["states"], 4);
  const auto reach = testing::run_cli("2cm reach " + out + " --from P@0,0,0 --to P@1/2,6,-4 --json");
  EXPECT_TRUE(support::Json::parse(reach.out)["reachable"].get<bool>()) << reach.out << reach.err;
}

}  // namespace
}  // namespace footlab::automata
