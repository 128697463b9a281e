// footlab swept build|query|mesh|render on a small model, and their one-line errors.
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "support/files.hpp"
#include "support/json.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::testing {
namespace {

struct SweptFiles {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / ("footlab-swept-cli-" + std::to_string(::getpid()));
  std::filesystem::path model = dir / "model.json", swept = dir / "swept.bin", points = dir / "points.txt";
  SweptFiles() {
    std::filesystem::create_directories(dir);
    support::write_file_atomic(model, R"({"left": [[0.15, -0.21, 10], [0.0, -0.19, 0]]})");
    // Inside the support foot's sole, above the swept volume, and the mirror of the first.
    support::write_file_atomic(points, "# x y z\n0.01 0 0.03\n0 0 0.9\n0.01 -0.0 0.03\n");
  }
  ~SweptFiles() { std::filesystem::remove_all(dir); }
};

const SweptFiles& files() {
  static SweptFiles f;
  static const bool built = [] {
    const auto r = run_cli("swept build --model " + f.model.string() + " -o " + f.swept.string() +
                           " --samples 6000 --jobs 2 --json");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return r.exit_code == 0;
  }();
  EXPECT_TRUE(built);
  return f;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(SweptCli, BuildWritesEveryVolumeAndRemovesItsJournal) {
  const SweptFiles& f = files();
  EXPECT_TRUE(std::filesystem::exists(f.swept));
  EXPECT_FALSE(std::filesystem::exists(f.swept.string() + ".journal"));
}

TEST(SweptCli, QueryAnswersTheSignPerPointApproximatedAndDirect) {
  const SweptFiles& f = files();
  for (const std::string mode : {"", " --direct"}) {
    const auto r = run_cli("swept query " + f.swept.string() + " --transition 0 --points " + f.points.string() + mode);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto rows = lines(r.out);
    ASSERT_EQ(rows.size(), 4u) << r.out;
    EXPECT_EQ(rows[0].substr(0, 6), "x,y,z,");
    EXPECT_EQ(rows[1].back(), '1') << mode << ": the sole of the support foot is inside";
    EXPECT_EQ(rows[2].back(), '0') << mode << ": 90 cm above the floor is outside";
  }
  const auto j = run_cli("swept query " + f.swept.string() + " --transition 1 --support right --points " +
                         f.points.string() + " --json");
  ASSERT_EQ(j.exit_code, 0) << j.err;
  const support::Json doc = support::parse_json(j.out, "stdout");
  EXPECT_EQ(doc["points"].size(), 3u);
  EXPECT_TRUE(doc["points"][0]["inside"].get<bool>());  // the right support foot's sole
}

TEST(SweptCli, MeshWritesAPlyFile) {
  const SweptFiles& f = files();
  const auto ply = f.dir / "v.ply";
  const auto r = run_cli("swept mesh " + f.swept.string() + " --transition 1 -o " + ply.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = support::read_file(ply);
  EXPECT_EQ(text.rfind("ply\nformat ascii 1.0\n", 0), 0u);
  const auto at = text.find("element face ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stol(text.substr(at + 13)), 100);
}

TEST(SweptCli, RenderWritesThePicture) {
  const SweptFiles& f = files();
  const auto png = f.dir / "v.png";
  const auto r = run_cli("swept render " + f.swept.string() + " --transitions 0,1 -o " + png.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(png), 10000u);
}

TEST(SweptCli, BadInputGivesOneLine) {
  const SweptFiles& f = files();
  const std::string q = "swept query " + f.swept.string() + " --points " + f.points.string();
  EXPECT_TRUE(is_one_line_input_error(run_cli(q + " --transition 2")));
  EXPECT_TRUE(is_one_line_input_error(run_cli(q + " --transition 0 --support middle")));
  const auto bad_points = f.dir / "bad.txt";
  support::write_file_atomic(bad_points, "0 0\n");
  const auto r = run_cli("swept query " + f.swept.string() + " --transition 0 --points " + bad_points.string());
  EXPECT_TRUE(is_one_line_input_error(r));
  EXPECT_NE(r.err.find("line 1"), std::string::npos) << r.err;
  const auto bad_model = f.dir / "bad-model.json";
  support::write_file_atomic(bad_model, R"({"left": [[2.0, -0.2, 0]]})");  // out of the legs' reach
  const auto out = f.dir / "never.bin";
  const auto b = run_cli("swept build --model " + bad_model.string() + " -o " + out.string() + " --samples 1000");
  EXPECT_TRUE(is_one_line_input_error(b)) << b.err;
  EXPECT_NE(b.err.find("left[0]"), std::string::npos) << b.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_FALSE(std::filesystem::exists(out.string() + ".journal"));
  const auto not_swept = run_cli("swept mesh " + f.model.string() + " --transition 0 -o " + (f.dir / "x.ply").string());
  EXPECT_TRUE(is_one_line_input_error(not_swept));
}

}  // namespace
}  // namespace footlab::testing
