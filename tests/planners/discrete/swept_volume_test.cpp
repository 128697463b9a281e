// The swept-volume approximations: what the planner relies on (signs that match the direct C_z,
// the mirror for the right foot), the checksummed file, the resumable build, and the same volumes
// whatever the thread count.
#include <filesystem>
#include <fstream>
#include <numbers>

#include <gtest/gtest.h>

#include "planners/approx/format.hpp"
#include "planners/discrete/swept_format.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/rng.hpp"
#include "tests/cli_runner.hpp"

namespace footlab::planners::discrete {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const std::vector<wpg::Placement> kModel{{0.15, -0.21, 10 * kDeg}, {0.0, -0.19, 0}, {-0.1, -0.25, -15 * kDeg}};

SweptBuildOptions small_options(int jobs = 1) {
  SweptBuildOptions o;
  o.samples = 8000;
  o.meshes = false;
  o.jobs = jobs;
  o.seed = 3;
  return o;
}

const SweptVolumes& small_volumes() {
  static const SweptVolumes v = SweptVolumes::build(robot::default_robot(), kModel, small_options(2));
  return v;
}

std::string approximation_bytes(const SweptVolumes& v) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i) out += serialise_volume(v.volume(i)).substr(0, 9 * 8) + approx::serialise(v.volume(i).approximation);
  return out;
}

std::filesystem::path temp(const std::string& name) {
  return std::filesystem::temp_directory_path() / ("footlab-swept-" + std::to_string(::getpid()) + "-" + name);
}

TEST(SweptVolume, SignsAgreeWithTheDirectFunctionAwayFromTheSurface) {
  const SweptVolumes& v = small_volumes();
  ASSERT_EQ(v.size(), kModel.size());
  support::Rng rng(11);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const SweptDistance C = v.direct(robot::default_robot(), i);
    const Box3 b = v.bounds(i);
    std::size_t far = 0, agree = 0;
    for (int k = 0; k < 20000; ++k) {
      Eigen::Vector3d p;
      for (int d = 0; d < 3; ++d) p[d] = rng.uniform(b.lo[d] - 0.05, b.hi[d] + 0.05);
      const double c = C(p);
      if (std::abs(c) < 0.02) continue;  // the band around the zero level is the claim's business
      ++far;
      agree += (c <= 0) == v.inside(i, p);
    }
    EXPECT_GT(static_cast<double>(agree), 0.99 * static_cast<double>(far)) << "volume " << i;
  }
}

TEST(SweptVolume, RightSupportReadsTheMirroredVolume) {
  const SweptVolumes& v = small_volumes();
  support::Rng rng(12);
  for (std::size_t i = 0; i < v.size(); ++i) {
    const wpg::Placement l = v.transition(i, Side::left), r = v.transition(i, Side::right);
    EXPECT_EQ(r.x, l.x);
    EXPECT_EQ(r.y, -l.y);
    EXPECT_EQ(r.yaw, -l.yaw);
    const Box3 bl = v.bounds(i, Side::left), br = v.bounds(i, Side::right);
    for (int k = 0; k < 1000; ++k) {
      Eigen::Vector3d p;
      for (int d = 0; d < 3; ++d) p[d] = rng.uniform(br.lo[d], br.hi[d]);
      EXPECT_TRUE(bl.contains(mirror(p)));
      EXPECT_EQ(v.value(i, p, Side::right), v.value(i, mirror(p), Side::left));
    }
  }
}

TEST(SweptVolume, SameVolumesWhateverTheThreadCount) {
  const SweptVolumes one = SweptVolumes::build(robot::default_robot(), kModel, small_options(1));
  EXPECT_EQ(approximation_bytes(one), approximation_bytes(small_volumes()));
}

TEST(SweptVolume, FileRoundTrip) {
  const auto path = temp("roundtrip.bin");
  small_volumes().save(path);
  const SweptVolumes back = SweptVolumes::load(path);
  EXPECT_EQ(serialise(back), serialise(small_volumes()));
  EXPECT_EQ(back.margin(), kThesisMargin);
  std::filesystem::remove(path);
}

TEST(SweptVolume, TruncatedOrAlteredFileIsRefused) {
  const std::string bytes = serialise(small_volumes());
  EXPECT_THROW(deserialise_volumes(bytes.substr(0, bytes.size() - 1), "f"), InputError);
  EXPECT_THROW(deserialise_volumes(bytes.substr(0, bytes.size() / 2), "f"), InputError);
  for (std::size_t at : {std::size_t{9}, std::size_t{40}, bytes.size() / 3, bytes.size() - 9}) {
    std::string altered = bytes;
    altered[at] ^= 0x10;
    EXPECT_THROW(deserialise_volumes(altered, "f"), InputError) << "byte " << at;
  }
  EXPECT_THROW(deserialise_volumes("FOOTAPX\nxxxx", "f"), InputError);
}

TEST(SweptVolume, CliRefusesATruncatedFileWithOneLine) {
  const auto path = temp("truncated.bin");
  const std::string bytes = serialise(small_volumes());
  support::write_file_atomic(path, bytes.substr(0, bytes.size() - 100));
  const auto points = temp("points.txt");
  support::write_file_atomic(points, "0 0 0.05\n");
  const auto r = testing::run_cli("swept query " + path.string() + " --transition 0 --points " + points.string());
  EXPECT_TRUE(testing::is_one_line_input_error(r)) << r.err;
  EXPECT_NE(r.err.find(path.string()), std::string::npos);
  EXPECT_TRUE(r.out.empty());
  std::filesystem::remove(path);
  std::filesystem::remove(points);
}

TEST(SweptVolume, BuildResumesFromItsJournal) {
  const robot::Robot& robot = robot::default_robot();
  SweptBuildOptions o = small_options(1);
  o.journal = temp("resume.journal");
  std::filesystem::remove(o.journal);
  // A build killed after volume 1 and during volume 2: the journal holds volume 1 and the
  // first part of volume 2's record.
  const SweptVolume v1 = build_volume(robot, kModel[1], o, support::derive_seed(o.seed, 1));
  const SweptVolume v2 = build_volume(robot, kModel[2], o, support::derive_seed(o.seed, 2));
  {
    BuildJournal journal(o.journal, build_digest(robot, TransitionModel(kModel, robot.gait.via_z), o));
    EXPECT_TRUE(journal.finished().empty());
    journal.append(1, serialise_volume(v1));
    journal.append(2, serialise_volume(v2));
  }
  const auto full = std::filesystem::file_size(o.journal);
  std::filesystem::resize_file(o.journal, full - 50);  // volume 2's record cut by the kill
  const SweptVolumes resumed = SweptVolumes::build(robot, kModel, o);
  EXPECT_EQ(resumed.resumed_volumes(), 1u);
  EXPECT_EQ(resumed.volume(1).build_seconds, v1.build_seconds);  // read back, not rebuilt
  EXPECT_EQ(approximation_bytes(resumed), approximation_bytes(SweptVolumes::build(robot, kModel, small_options(1))));
  EXPECT_FALSE(std::filesystem::exists(o.journal));  // removed once the build is complete
}

TEST(SweptVolume, JournalOfOtherInputsIsStartedAfresh) {
  const robot::Robot& robot = robot::default_robot();
  SweptBuildOptions o = small_options(1);
  o.journal = temp("foreign.journal");
  {
    BuildJournal journal(o.journal, build_digest(robot, TransitionModel(kModel, robot.gait.via_z), o));
    journal.append(0, serialise_volume(build_volume(robot, kModel[0], o, support::derive_seed(o.seed, 0))));
  }
  SweptBuildOptions other = o;
  other.seed = 4;
  EXPECT_TRUE(BuildJournal(o.journal, build_digest(robot, TransitionModel(kModel, robot.gait.via_z), other)).finished().empty());
  std::filesystem::remove(o.journal);
}

TEST(SweptVolume, ReadsTheModelFile) {
  const auto path = temp("model.json");
  support::write_file_atomic(path, R"({"left": [[0.1, -0.2, 15], [0, -0.19, 0]], "right": []})");
  const auto model = read_transition_model(path);
  ASSERT_EQ(model.size(), 2u);
  EXPECT_DOUBLE_EQ(model[0].yaw, 15 * kDeg);
  support::write_file_atomic(path, R"({"left": [[0.1, -0.2]]})");
  try {
    read_transition_model(path);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("left[0]"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace footlab::planners::discrete
