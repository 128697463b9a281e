// The continuous planner's model: the robot file's section, the recorded box sizes against a
// fresh measurement, and Φ's parameters against f_sigma on sampled admitted pairs.
#include <gtest/gtest.h>

#include <fstream>

#include "planners/continuous/box_sizing.hpp"
#include "planners/continuous/model.hpp"
#include "planners/robot/robot_model.hpp"
#include "support/rng.hpp"
#include "support/error.hpp"

namespace footlab::planners::continuous {
namespace {

TEST(ContinuousModel, LoadsTheRobotFilesSection) {
  const ContinuousModel& m = default_continuous_model();
  EXPECT_DOUBLE_EQ(m.h_m, 0.18);
  EXPECT_GT(m.planning_margin, m.construction_margin);
  EXPECT_GT(m.lower.length, robot::default_robot().legs.foot_length);
  const double L = raw_lift_fraction(m);
  EXPECT_GT(L, 0);
  EXPECT_LT(L, 1);
}

TEST(ContinuousModel, RecordedBoxesHoldTheMeasuredOnes) {
  const ContinuousModel& m = default_continuous_model();
  const BoxMeasurement b = measure_boxes(robot::default_robot(), m, 100, 7, 2);
  std::cout << b.to_json().dump() << "\n";
  EXPECT_EQ(b.unreachable_samples, 0u);
  EXPECT_TRUE(box_holds(m.lower, b.lower));
  EXPECT_TRUE(box_holds(m.upper, b.upper));
  // Not over-conservative: within 3 cm of the measurement on each side.
  EXPECT_LT(m.lower.length - b.lower.length, 0.06);
  EXPECT_LT(m.lower.width - b.lower.width, 0.06);
}

TEST(ContinuousModel, AdmittedPairsAreFeasibleSteps) {
  const ContinuousModel& m = default_continuous_model();
  const PairVerification v = verify_pairs(robot::default_robot(), m, 100, 11, 2);
  std::cout << v.to_json().dump() << "\n";
  EXPECT_GE(v.worst_f_sigma, 0);
  EXPECT_GE(v.worst_raw_f_sigma, 0);
  EXPECT_TRUE(v.raw_kinematic);
}

// stance_admitted filters with doubles before GMP: it must give geometry's exact answer, also on
// stances put on the boundaries of the E sets (lateral offset h, distance r) up to rounding.
TEST(ContinuousModel, StanceAdmittedIsTheExactTest) {
  const ContinuousModel& m = default_continuous_model();
  geometry::SteppingModel exact;
  exact.params = m.phi.params();
  exact.interior = true;
  support::Rng rng(11);
  std::size_t admitted = 0, near_boundary = 0;
  for (int i = 0; i < 20000; ++i) {
    const geometry::FootPose left{{rng.uniform(0, 4), rng.uniform(0, 4)}, rng.uniform(-M_PI, M_PI)};
    const double yaw = left.theta + rng.uniform(-0.3, 0.3);
    geometry::Vec2 offset{rng.uniform(-m.phi.r, m.phi.r), -rng.uniform(0, m.phi.r)};  // in the left foot's frame
    if (i % 4 == 1) offset.y = -m.phi.h * (1 + rng.uniform(-1e-12, 1e-12)), ++near_boundary;
    if (i % 4 == 2) {
      const double a = rng.uniform(-M_PI, 0);
      offset = {m.phi.r * (1 + rng.uniform(-1e-12, 1e-12)) * std::cos(a), m.phi.r * std::sin(a)};
      ++near_boundary;
    }
    const geometry::FootPose right{left.p + geometry::rotate(offset, left.theta), yaw};
    const geometry::Stance s{left, right};
    const bool want = geometry::stance_acceptable(exact, s);
    ASSERT_EQ(stance_admitted(m, s), want) << "stance " << i;
    admitted += want;
  }
  EXPECT_GT(admitted, 1000u);
  EXPECT_GT(near_boundary, 1000u);
}

// Poses along a path carry unwrapped yaws: a step between yaws 3.1 and -3.1 (or 3.1 + 2π) turns
// by 0.083 rad, not by 6.2 (the raw walk would turn the waist all the way round).
TEST(ContinuousModel, RelativePlacementTurnsTheShorterWay) {
  const geometry::FootPose a{{1, 2}, 3.1}, b{{1.1, 2}, -3.1}, c{{1.1, 2}, 3.1 + 2 * M_PI};
  EXPECT_NEAR(relative_placement(a, b).yaw, 2 * M_PI - 6.2, 1e-12);
  EXPECT_NEAR(relative_placement(a, c).yaw, 0, 1e-12);
  EXPECT_NEAR(relative_placement(b, a).yaw, 6.2 - 2 * M_PI, 1e-12);
}

TEST(ContinuousModel, BadSectionIsAnInputError) {
  const auto path = std::filesystem::temp_directory_path() / "footlab-continuous-bad.yaml";
  std::ifstream in(robot::default_robot_path());
  std::string text((std::istreambuf_iterator<char>(in)), {});
  const auto at = text.find("planning: 0.03");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, 14, "planning: 0.001");
  std::ofstream(path) << text;
  try {
    load_continuous_model(path);
    FAIL() << "accepted a planning margin below the construction margin";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("margins.planning"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace footlab::planners::continuous
