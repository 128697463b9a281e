#include <cmath>

#include <gtest/gtest.h>

#include "planners/approx/box.hpp"
#include "planners/approx/expression.hpp"
#include "planners/approx/swept_cube.hpp"
#include "support/error.hpp"

using namespace footlab::planners::approx;
using footlab::InputError;

TEST(Expression, EvaluatesOverX1ToXm) {
  const Function f = expression_function("0.5 - sqrt(x1^2 + x2^2) + 0*x3", 3, "--function");
  const double x[3] = {0.3, 0.4, 7};
  EXPECT_NEAR(f(x), 0.0, 1e-15);
}

TEST(Expression, RejectsUnknownVariablesAndSyntaxErrors) {
  EXPECT_THROW(expression_function("x1 + x3", 2, "--function"), InputError);
  EXPECT_THROW(expression_function("x1 +* 2", 1, "--function"), InputError);
  EXPECT_THROW(function_from_text("@no-such", 2, "--function"), InputError);
  EXPECT_THROW(function_from_text("@ball-2d", 3, "--function"), InputError);
}

TEST(Box, ParsesAndRejects) {
  const Box b = parse_box("-1,1,0,2", "--box");
  EXPECT_EQ(b.dimension(), 2u);
  EXPECT_EQ(b.volume(), 4.0);
  EXPECT_THROW(parse_box("0,1,2", "--box"), InputError);
  EXPECT_THROW(parse_box("1,0", "--box"), InputError);
  EXPECT_THROW(parse_box("a,1", "--box"), InputError);
}

TEST(SweptCube, DistanceIsZeroInsideAndExactOutside) {
  CubePose p{{0, 0, 0}, {1, 0, 0, 0, 1, 0, 0, 0, 1}};
  const double inside[3] = {0.1, -0.1, 0.05}, face[3] = {0.5, 0, 0}, corner[3] = {0.5, 0.5, 0.5};
  EXPECT_EQ(distance_to_cube(p, 0.2, inside), 0.0);
  EXPECT_NEAR(distance_to_cube(p, 0.2, face), 0.3, 1e-15);
  EXPECT_NEAR(distance_to_cube(p, 0.2, corner), std::sqrt(3 * 0.09), 1e-15);
  const SweptCube s = SweptCube::figure_3_3();
  EXPECT_EQ(s.poses.size(), 201u);
  EXPECT_NEAR(s(s.poses[100].centre.data()), -s.tau, 1e-15);  // on the trajectory: -tau
}
