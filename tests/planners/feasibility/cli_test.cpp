#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "planners/approx/format.hpp"
#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"
#include "tests/planners/feasibility/permissive_approximation.hpp"

namespace footlab::planners::feasibility {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_feasibility_cli_test";
  fs::create_directories(dir);
  return dir / name;
}

TEST(Cli, StepPrintsFSigmaAndItsTerms) {
  const auto r = testing::run_cli("feasibility step --from 0,0.19,0 --to 0.05,0.2,3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::Json::parse(r.out);
  for (const char* t : {"self_collision", "joint_limits", "zmp_deviation", "zmp_variance"})
    EXPECT_TRUE(doc["terms"].contains(t)) << t;
  EXPECT_EQ(doc["feasible"].get<bool>(), doc["f_sigma"].get<double>() > 0);
  const auto bad = testing::run_cli("feasibility step --from 0,0.19 --to 0,0.19,0");
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("--from"), std::string::npos);
}

TEST(Cli, CheckPrintsOneValuePerLineInOrder) {
  const fs::path pts = scratch("points.txt");
  support::write_file_atomic(pts, "0 0.19 0 0.19\n# out of reach:\n0 0.19 0.9 0.19\n-0.25 0.29 0.25 0.29\n");
  const auto r = testing::run_cli("feasibility check --points " + pts.string() + " --jobs 2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string a, b, c, d;
  in >> a >> b >> c;
  EXPECT_GT(std::stod(a), 0);
  EXPECT_EQ(b, "-inf");
  EXPECT_LT(std::stod(c), 0);
  EXPECT_FALSE(in >> d);
  // The same value as `step` for the same step.
  const auto s = testing::run_cli("feasibility step --from 0,0.19,0 --to 0,0.19,0 --json");
  EXPECT_EQ(std::stod(a), support::Json::parse(s.out)["f_sigma"].get<double>());
  support::write_file_atomic(pts, "0 0.19 zero 0.19\n");
  const auto bad = testing::run_cli("feasibility check --points " + pts.string());
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("line 1"), std::string::npos);
}

TEST(Cli, BuildWritesTheApproxFormatAndResumes) {
  const fs::path bin = scratch("FEAS.bin"), journal = scratch("FEAS.bin.journal"), pts = scratch("q.txt");
  fs::remove(journal);
  const auto first = testing::run_cli("feasibility build --samples 200 --jobs 2 --json -o " + bin.string());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  EXPECT_EQ(support::Json::parse(first.out)["evaluated"].get<int>(), 200);
  EXPECT_TRUE(fs::exists(journal));
  const auto again = testing::run_cli("feasibility build --samples 250 --jobs 2 --json -o " + bin.string());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  const support::Json doc = support::Json::parse(again.out);
  EXPECT_EQ(doc["replayed"].get<int>(), 200);
  EXPECT_EQ(doc["samples"].get<int>(), 250);
  // The default, terms: four fits, of which each leaf keeps those that can be a negative minimum
  // in it (version 3); --all-terms keeps the four (version 2), with the same answers.
  EXPECT_EQ(approx::load(bin).data().components, 4u);
  EXPECT_FALSE(approx::load(bin).data().leaf_blocks.empty());
  // approx eval reads the file.
  support::write_file_atomic(pts, "0 0.2 0 0.2\n0.1 0.25 -0.1 0.2\n");
  const auto eval = testing::run_cli("approx eval " + bin.string() + " --points " + pts.string());
  ASSERT_EQ(eval.exit_code, 0) << eval.err;
  EXPECT_EQ(std::count(eval.out.begin(), eval.out.end(), '\n'), 2);
  const auto all = testing::run_cli("feasibility build --samples 250 --all-terms -o " + bin.string());
  ASSERT_EQ(all.exit_code, 0) << all.err;
  EXPECT_TRUE(approx::load(bin).data().leaf_blocks.empty());
  const auto eval_all = testing::run_cli("approx eval " + bin.string() + " --points " + pts.string());
  ASSERT_EQ(eval_all.exit_code, 0) << eval_all.err;
  const auto signs_of = [](const std::string& text) {
    std::string out;
    for (std::size_t at = 0; at < text.size(); at = text.find('\n', at) + 1) out += text[at] == '-' ? '-' : '+';
    return out;
  };
  EXPECT_EQ(signs_of(eval_all.out), signs_of(eval.out));
  const auto bad = testing::run_cli("feasibility build --samples 0 -o " + bin.string());
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  // The margin as one fit a leaf (version 1) on request.
  const auto margin = testing::run_cli("feasibility build --samples 100 --target margin --no-journal -o " + bin.string());
  ASSERT_EQ(margin.exit_code, 0) << margin.err;
  EXPECT_EQ(approx::load(bin).data().components, 1u);
  // The thesis's sign-only form on request; an unknown target is bad input.
  const auto sign = testing::run_cli("feasibility build --samples 100 --target sign --no-journal --json -o " + bin.string());
  ASSERT_EQ(sign.exit_code, 0) << sign.err;
  EXPECT_EQ(support::Json::parse(sign.out)["target"].get<std::string>(), "sign(f_sigma)");
  const approx::CompiledApproximation signs = approx::load(bin);
  for (double v : signs.data().sample_values) EXPECT_TRUE(v == 1.0 || v == -1.0) << v;
  // --target terms learns f_sigma's four terms separately, --basis names the local fits: a
  // file of 4 components (version 2) in the quadratic basis, which approx eval reads like the
  // others; a wrong basis is bad input.
  const auto quadratic =
      testing::run_cli("feasibility build --samples 100 --target terms --basis quadratic --no-journal --json -o " + bin.string());
  ASSERT_EQ(quadratic.exit_code, 0) << quadratic.err;
  EXPECT_EQ(approx::load(bin).data().components, 4u);
  EXPECT_EQ(approx::load(bin).data().basis.name(), "quadratic");
  const auto eval2 = testing::run_cli("approx eval " + bin.string() + " --points " + pts.string());
  ASSERT_EQ(eval2.exit_code, 0) << eval2.err;
  EXPECT_EQ(std::count(eval2.out.begin(), eval2.out.end(), '\n'), 2);
  const auto basis = testing::run_cli("feasibility build --samples 100 --basis cubic -o " + bin.string());
  EXPECT_TRUE(testing::is_one_line_input_error(basis)) << basis.err;
  EXPECT_NE(basis.err.find("--basis"), std::string::npos);
  const auto target = testing::run_cli("feasibility build --samples 100 --target step -o " + bin.string());
  EXPECT_TRUE(testing::is_one_line_input_error(target)) << target.err;
  EXPECT_NE(target.err.find("--target"), std::string::npos);
  const auto one_signed = testing::run_cli("feasibility build --samples 100 --one-signed linear -o " + bin.string());
  EXPECT_TRUE(testing::is_one_line_input_error(one_signed)) << one_signed.err;
  EXPECT_NE(one_signed.err.find("--one-signed"), std::string::npos);
}

TEST(Cli, RegionAndSteer) {
  const fs::path bin = scratch("FEAS2.bin"), region = scratch("REGION.json"), stream = scratch("STREAM.json"),
                 walk = scratch("WALK.csv");
  ASSERT_EQ(testing::run_cli("feasibility build --samples 300 --no-journal -o " + bin.string()).exit_code, 0);
  const auto r = testing::run_cli("feasibility region " + bin.string() + " -o " + region.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const support::Json doc = support::read_json_file(region);
  ASSERT_EQ(doc["A"].size(), doc["b"].size());
  EXPECT_GE(doc["A"].size(), 3u);
  support::write_file_atomic(stream, R"({"period_s": 0.02, "step_period_s": 0.8, "requests": [[0.05, 0.2, 0], [0.0, 0.2, 2]]})");
  fs::remove(walk);
  const auto s = testing::run_cli("feasibility steer " + stream.string() + " --approximation " + bin.string() +
                                  " --json -o " + walk.string());
  // Two requests, no step boundary: nothing executed, an input error without output.
  EXPECT_TRUE(testing::is_one_line_input_error(s)) << s.err;
  EXPECT_FALSE(fs::exists(walk));
  std::string many = R"({"period_s": 0.02, "step_period_s": 0.8, "requests": [)";
  for (int i = 0; i < 160; ++i) many += std::string(i ? "," : "") + "[0.0, 0.2, 0]";
  support::write_file_atomic(stream, many + "]}");
  const auto ok = testing::run_cli("feasibility steer " + stream.string() + " --approximation " + bin.string() +
                                   " --json -o " + walk.string());
  if (ok.exit_code == 0) {
    const support::Json out = support::Json::parse(ok.out);
    EXPECT_EQ(out["requests"].get<int>(), 160);
    EXPECT_EQ(out["steps_executed"].get<int>() + out["idle_step_periods"].get<int>(), 4);
    EXPECT_TRUE(fs::exists(walk));
  } else {
    EXPECT_TRUE(testing::is_one_line_input_error(ok)) << ok.err;  // the crude approximation refused every request
  }
  support::write_file_atomic(stream, R"({"period_s": 0, "step_period_s": 0.8, "requests": [[0, 0.2, 0]]})");
  const auto bad = testing::run_cli("feasibility steer " + stream.string() + " --approximation " + bin.string() + " -o " + walk.string());
  EXPECT_TRUE(testing::is_one_line_input_error(bad)) << bad.err;
  EXPECT_NE(bad.err.find("period_s"), std::string::npos);
}

TEST(Cli, SteerMechanisms) {
  const fs::path bin = scratch("PERMISSIVE.bin"), stream = scratch("STREAM2.json"), walk = scratch("WALK2.csv");
  approx::save(permissive_approximation(), bin);
  // One period: 20 steps in place, then 20 requests of a narrow stance turned in by 20 degrees.
  std::string text = R"({"period_s": 0.02, "step_period_s": 0.8, "requests": [)";
  for (int i = 0; i < 40; ++i) text += std::string(i ? "," : "") + (i < 20 ? "[0.0, 0.19, 0]" : "[0.0, 0.175, -20]");
  support::write_file_atomic(stream, text + "]}");
  const std::string command = "feasibility steer " + stream.string() + " --approximation " + bin.string() + " -o " + walk.string();
  const auto thesis = testing::run_cli(command + " --mechanism thesis --json");
  ASSERT_EQ(thesis.exit_code, 0) << thesis.err;
  const support::Json t = support::Json::parse(thesis.out);
  EXPECT_EQ(t["mechanism"].get<std::string>(), "thesis");
  EXPECT_EQ(t["steps_executed"].get<int>(), 1);
  EXPECT_EQ(t["as_walked"]["steps_walked"].get<int>(), 1);
  EXPECT_EQ(t["as_walked"]["infeasible_by_f_sigma"].get<int>(), 1);
  EXPECT_FALSE(t.contains("verification"));
  const auto verified = testing::run_cli(command + " --json");  // the default
  ASSERT_EQ(verified.exit_code, 0) << verified.err;
  const support::Json v = support::Json::parse(verified.out);
  EXPECT_EQ(v["mechanism"].get<std::string>(), "verified");
  EXPECT_EQ(v["steps_executed"].get<int>(), 1);
  EXPECT_EQ(v["as_walked"]["infeasible_by_f_sigma"].get<int>(), 0);
  EXPECT_LE(v["as_walked"]["largest_difference_from_executed"].get<double>(), 1e-12);
  EXPECT_EQ(v["verification"]["vetoed_candidates"].get<int>(), 1);
  EXPECT_EQ(v["verification"]["fallbacks_used"].get<int>(), 1);
  EXPECT_EQ(v["verification"]["f_sigma_evaluations"]["max_per_boundary"].get<int>(), 2);
  const support::Json file = support::read_json_file(scratch("WALK2.json"));
  EXPECT_EQ(file["steps"][0]["request_index"].get<int>(), 19);
  EXPECT_EQ(file["steps"][0]["fallback"].get<int>(), 20);
  // Budget 1: the candidate is vetoed and nothing else may be tried: no step, no walk.
  fs::remove(walk);
  const auto none = testing::run_cli(command + " --budget 1");
  EXPECT_TRUE(testing::is_one_line_input_error(none)) << none.err;
  EXPECT_FALSE(fs::exists(walk));
  for (const std::string flag : {"--mechanism fast", "--mechanism", "--budget 0", "--budget 1001", "--budget two", "--jobs 0"}) {
    const auto bad = testing::run_cli(command + " " + flag);
    EXPECT_TRUE(testing::is_one_line_input_error(bad)) << flag << ": " << bad.err;
    EXPECT_NE(bad.err.find(flag.substr(0, flag.find(' '))), std::string::npos) << flag << ": " << bad.err;
  }
}

}  // namespace
}  // namespace footlab::planners::feasibility
