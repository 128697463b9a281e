#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "planners/robot/kinematics.hpp"
#include "planners/robot/polynomial_sincos.hpp"
#include "tests/planners/robot/ulp_distance.hpp"
#include "support/rng.hpp"

namespace footlab::planners::robot {
namespace {

using testing::steps_between;

TEST(PolynomialSincos, WithinTwoDoublesOfTheLibraryOnRandomArguments) {
  support::Rng rng(12);
  std::int64_t worst = 0;
  int exact = 0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    // Yaws of several turns, small angles, and large arguments (|x| < 2^20 is the domain).
    double x = rng.uniform(-20, 20);
    if (i % 3 == 1) x = std::ldexp(rng.uniform(-1, 1), -static_cast<int>(rng.uniform(0, 40)));
    if (i % 3 == 2) x = rng.uniform(-1e6, 1e6);
    const SinCos ours = polynomial_sincos(x);
    const double s = std::sin(x), c = std::cos(x);
    ASSERT_EQ(std::signbit(ours.sin), std::signbit(s)) << "x = " << x;
    ASSERT_EQ(std::signbit(ours.cos), std::signbit(c)) << "x = " << x;
    const std::int64_t d = std::max(steps_between(ours.sin, s), steps_between(ours.cos, c));
    worst = std::max(worst, d);
    exact += d == 0;
  }
  EXPECT_LE(worst, 2);
  EXPECT_GT(exact, n / 2);
}

// At the zeros of sin and cos (multiples of pi/2 rounded to doubles) the result is ~1e-16 and
// the three-part pi/2 of the reduction leaves an absolute error ~1e-31: a few more doubles there.
TEST(PolynomialSincos, ExactAtZeroAndCloseAtTheQuadrantEdges) {
  EXPECT_EQ(polynomial_sincos(0.0).sin, 0.0);
  EXPECT_EQ(polynomial_sincos(0.0).cos, 1.0);
  auto close = [](double ours, double library) {
    return std::abs(library) < 1e-15 ? std::abs(ours - library) < 1e-30 : steps_between(ours, library) <= 2;
  };
  for (int k = -8; k <= 8; ++k) {
    const double x = k * 0.7853981633974483;  // multiples of pi/4: every quadrant and its edges
    EXPECT_TRUE(close(polynomial_sincos(x).sin, std::sin(x))) << "x = " << x;
    EXPECT_TRUE(close(polynomial_sincos(x).cos, std::cos(x))) << "x = " << x;
  }
}

// The batch form (vectorised, AVX2 where the CPU has it, or the x86-64 baseline) gives the bits
// of YawPose::at.
TEST(PolynomialSincos, BatchOfPosesEqualsOnePoseAtATimeWithEitherInstructionSet) {
  support::Rng rng(13);
  std::vector<YawPose> best(1001), baseline(1001);
  for (std::size_t i = 0; i < best.size(); ++i) best[i].yaw = baseline[i].yaw = rng.uniform(-20, 20);
  set_cos_sin(best);
  set_cos_sin(baseline, Isa::baseline);
  for (std::size_t i = 0; i < best.size(); ++i) {
    const YawPose one = YawPose::at(0, 0, 0, best[i].yaw);
    EXPECT_EQ(best[i].cos_yaw, one.cos_yaw);
    EXPECT_EQ(best[i].sin_yaw, one.sin_yaw);
    EXPECT_EQ(baseline[i].cos_yaw, one.cos_yaw);
    EXPECT_EQ(baseline[i].sin_yaw, one.sin_yaw);
  }
}

}  // namespace
}  // namespace footlab::planners::robot
