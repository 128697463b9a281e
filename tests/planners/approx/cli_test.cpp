// footlab approx: the verbs end to end, and one-line errors with exit code 2 on bad input.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "../../cli_runner.hpp"

using footlab::testing::is_one_line_input_error;
using footlab::testing::run_cli;

namespace {

std::filesystem::path temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("footlab-approx-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d;
}

void write(const std::filesystem::path& p, const std::string& text) { std::ofstream(p) << text; }

}  // namespace

TEST(ApproxCli, BuildEvalTestRender2d) {
  const auto d = temp_dir();
  const std::string bin = (d / "disc.bin").string();
  auto r = run_cli("approx build --function '0.5 - sqrt(x1^2 + x2^2)' --box -1,1,-1,1 --samples 3000 --seed 7 -o " +
                   bin + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("\"seed\": 7"), std::string::npos);
  write(d / "pts.txt", "0 0\n# a comment\n\n0.9 0.9\n");
  r = run_cli("approx eval " + bin + " --points " + (d / "pts.txt").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const double inside = std::stod(r.out), outside = std::stod(r.out.substr(r.out.find('\n') + 1));
  EXPECT_GT(inside, 0);
  EXPECT_LT(outside, 0);
  r = run_cli("approx test " + bin + " --function '0.5 - sqrt(x1^2 + x2^2)' --points 5000 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key : {"\"accuracy\"", "\"false_positive_rate\"", "\"false_negative_rate\"", "\"seed\": 3"})
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  r = run_cli("approx render " + bin + " -o " + (d / "disc.svg").string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::file_size(d / "disc.svg") > 1000);
}

TEST(ApproxCli, Render3dWritesMeshAndPicture) {
  const auto d = temp_dir();
  const std::string bin = (d / "ball3.bin").string();
  auto r = run_cli("approx build --function '0.6 - sqrt(x1^2 + x2^2 + x3^2)' --box -1,1,-1,1,-1,1 --samples 3000 -o " + bin);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = run_cli("approx render " + bin + " -o " + (d / "ball3.svg").string() + " --resolution 24");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream obj(d / "ball3.obj");
  std::string line;
  int faces = 0;
  while (std::getline(obj, line)) faces += line.rfind("f ", 0) == 0;
  EXPECT_GT(faces, 100);
}

TEST(ApproxCli, BadInputIsOneLineAndExitCode2) {
  const auto d = temp_dir();
  const std::string bin = (d / "ok.bin").string();
  ASSERT_EQ(run_cli("approx build --function 'x1' --box 0,1 --samples 50 -o " + bin).exit_code, 0);
  write(d / "bad-points.txt", "0.5\n0.1 0.2\n");
  write(d / "foreign.bin", "hello, this is not an approximation");
  std::string bytes;
  {
    std::ifstream in(bin, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  write(d / "truncated.bin", bytes.substr(0, bytes.size() / 2));
  std::string corrupted = bytes;
  corrupted[bytes.size() / 2] ^= 1;
  write(d / "corrupted.bin", corrupted);
  const std::string out = " -o " + (d / "x.bin").string();
  for (const std::string& cmd : {
           "approx build --function 'x1 +' --box 0,1 --samples 10" + out,
           "approx build --function 'x2' --box 0,1 --samples 10" + out,
           "approx build --function 'x1' --box 1,0 --samples 10" + out,
           "approx build --function 'x1' --box 0,1,2 --samples 10" + out,
           "approx build --function 'x1' --box 0,1 --samples 10 --variant best" + out,
           "approx build --function 'x1' --box 0,1 --samples 10 --nmax 5" + out,
           "approx eval " + bin + " --points " + (d / "bad-points.txt").string(),
           "approx eval " + bin + " --points " + (d / "missing.txt").string(),
           "approx eval " + (d / "foreign.bin").string() + " --points " + (d / "bad-points.txt").string(),
           "approx eval " + (d / "truncated.bin").string() + " --points " + (d / "bad-points.txt").string(),
           "approx test " + (d / "corrupted.bin").string() + " --function x1 --points 10",
           "approx test " + bin + " --function 'x1 + x2' --points 10",
           "approx render " + bin + " -o " + (d / "line.svg").string(),
       }) {
    const auto r = run_cli(cmd);
    EXPECT_TRUE(is_one_line_input_error(r)) << cmd << "\nexit " << r.exit_code << "\n" << r.err;
  }
}
