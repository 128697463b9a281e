#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>

#include "planners/robot/polynomial_atan2.hpp"
#include "tests/planners/robot/ulp_distance.hpp"
#include "support/rng.hpp"

namespace footlab::planners::robot {
namespace {

using testing::steps_between;

TEST(PolynomialAtan2, WithinTwoDoublesOfTheLibraryOnRandomArguments) {
  support::Rng rng(11);
  std::int64_t worst = 0;
  int exact = 0;
  const int n = 1000000;
  for (int i = 0; i < n; ++i) {
    double x = rng.uniform(-1, 1), y = rng.uniform(-1, 1);
    if (i % 2) x = std::ldexp(x, static_cast<int>(rng.uniform(-40, 40))), y = std::ldexp(y, static_cast<int>(rng.uniform(-40, 40)));
    const double ours = polynomial_atan2(y, x), library = std::atan2(y, x);
    ASSERT_EQ(std::signbit(ours), std::signbit(library)) << "y = " << y << ", x = " << x;
    const std::int64_t d = steps_between(ours, library);
    worst = std::max(worst, d);
    exact += d == 0;
  }
  EXPECT_LE(worst, 2);
  EXPECT_GT(exact, n / 2);
}

TEST(PolynomialAtan2, AxesDiagonalsAndSignedZerosAsTheLibrary) {
  const double values[] = {0.0, -0.0, 1.0, -1.0, 3.0, -2.5, 1e-300, -1e-300, 1e300};
  for (double y : values)
    for (double x : values) {
      if (y == 0 && x == 0) continue;  // outside the domain
      EXPECT_LE(steps_between(polynomial_atan2(y, x), std::atan2(y, x)), 1) << "y = " << y << ", x = " << x;
      EXPECT_EQ(std::signbit(polynomial_atan2(y, x)), std::signbit(std::atan2(y, x))) << "y = " << y << ", x = " << x;
    }
  EXPECT_EQ(polynomial_atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(polynomial_atan2(0.0, -1.0), std::atan2(0.0, -1.0));  // pi
  EXPECT_EQ(polynomial_atan2(1.0, 0.0), std::atan2(1.0, 0.0));    // pi / 2
}

}  // namespace
}  // namespace footlab::planners::robot
