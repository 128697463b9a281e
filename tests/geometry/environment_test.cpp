// Rationals and environment validation: every malformed input is an InputError naming the field.
#include <gtest/gtest.h>

#include "geometry/environment.hpp"
#include "geometry/rational.hpp"
#include "support/error.hpp"

using namespace footlab;
using namespace footlab::geometry;

namespace {
std::string error_of(const std::string& text) {
  try {
    environment_from_json(support::parse_json(text, "env.json"), "env.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Rational, ParsesFractionsAndDecimalsExactly) {
  EXPECT_EQ(parse_rational("3/7", "x"), Rational(3, 7));
  EXPECT_EQ(parse_rational("-6/4", "x"), Rational(-3, 2));
  EXPECT_EQ(parse_rational("0.125", "x"), Rational(1, 8));
  EXPECT_EQ(parse_rational("1e-3", "x"), Rational(1, 1000));
  EXPECT_EQ(parse_rational("0.1", "x"), Rational(1, 10));  // not the double 0.1
  EXPECT_THROW(parse_rational("1/0", "x"), InputError);
  EXPECT_THROW(parse_rational("abc", "x"), InputError);
  EXPECT_THROW(parse_rational("1.2.3", "x"), InputError);
}

TEST(Environment, ReadsRationalCoordinatesAndOrientsCounterClockwise) {
  auto env = environment_from_json(
      support::parse_json(R"({"start": [0, 0], "goal": ["10", "1/3"],
                              "polygons": [[[2, 2], [2, 3], [3, 3], [3, 2]]]})", "env.json"),
      "env.json");
  EXPECT_EQ(env.goal.y, Rational(1, 3));
  ASSERT_EQ(env.polygons.size(), 1u);
  // Given clockwise, stored counter-clockwise.
  EXPECT_EQ(env.polygons[0].exact[1].x, Rational(3));
}

TEST(Environment, RejectsMalformedInputNamingTheField) {
  const std::string square = "[[2, 2], [3, 2], [3, 3], [2, 3]]";
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [1, 1]})").find("polygons"), std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0], "goal": [1, 1], "polygons": []})").find("start"), std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [1, 1], "polygons": [], "extra": 1})").find("extra"), std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [[[2, 2], [3, 2]]]})").find("polygons[0]"),
            std::string::npos);
  // A bow tie is not simple.
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [[[2, 2], [3, 3], [3, 2], [2, 3]]]})")
                .find("simple"),
            std::string::npos);
  // Repeated vertex.
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [[[2, 2], [2, 2], [3, 3], [2, 3]]]})")
                .find("coincide"),
            std::string::npos);
  // Overlapping and touching polygons.
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [)" + square +
                     R"(, [[2.5, 2.5], [4, 2.5], [4, 4]]]})")
                .find("polygons[1]"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [)" + square +
                     R"(, [[3, 2], [4, 2], [4, 3]]]})")
                .find("disjoint"),
            std::string::npos);
  // One polygon inside another.
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": [9, 9], "polygons": [[[1, 1], [5, 1], [5, 5], [1, 5]], )" + square +
                     "]}")
                .find("disjoint"),
            std::string::npos);
  // Start on an obstacle's boundary, goal inside one.
  EXPECT_NE(error_of(R"({"start": [2, 2.5], "goal": [9, 9], "polygons": [)" + square + "]}").find("start"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": ["5/2", "5/2"], "polygons": [)" + square + "]}").find("goal"),
            std::string::npos);
  EXPECT_NE(error_of(R"({"start": [0, 0], "goal": ["x", 1], "polygons": []})").find("goal[0]"), std::string::npos);
}
