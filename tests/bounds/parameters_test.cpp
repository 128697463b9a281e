// Parameters: the standard values of §4.3.5 and name=value overrides.
#include <gtest/gtest.h>

#include "bounds/parameters.hpp"
#include "support/error.hpp"

namespace footlab::bounds {
namespace {

TEST(Parameters, StandardValues) {
  const Parameters p;
  EXPECT_EQ(p.r_T, 0.15);
  EXPECT_EQ(p.r_C, 0.15);
  EXPECT_EQ(p.r_F, 0.20);
  EXPECT_EQ(p.l, 0.30);
  EXPECT_EQ(p.r_max, 0.50);
  EXPECT_DOUBLE_EQ(p.lambda_min, kPi / 3);
  EXPECT_DOUBLE_EQ(p.lambda_max, kPi / 3);  // as printed (a typo: docs/bounds.md)
  EXPECT_DOUBLE_EQ(p.gamma_max, kPi / 4);
  EXPECT_NO_THROW(p.validate("defaults"));
}

TEST(Parameters, Overrides) {
  const Parameters p = parse_parameters({"lambda_max=2.5", "r_F=0.1"}, "--param");
  EXPECT_EQ(p.lambda_max, 2.5);
  EXPECT_EQ(p.r_F, 0.1);
  EXPECT_EQ(p.l, 0.30);
}

void expect_rejected(const std::vector<std::string>& overrides, const std::string& fragment) {
  try {
    parse_parameters(overrides, "--param");
    ADD_FAILURE() << "accepted " << overrides.front();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "--param");
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(Parameters, BadOverrides) {
  expect_rejected({"r_X=1"}, "unknown parameter 'r_X'");
  expect_rejected({"lambda_max"}, "name=value");
  expect_rejected({"l=abc"}, "not a finite number");
  expect_rejected({"l=1e999"}, "not a finite number");
  expect_rejected({"l=-0.3"}, "positive");
  expect_rejected({"r_max=0"}, "positive");
  expect_rejected({"gamma_max=1.0472"}, "gamma_max");  // >= pi/3
  expect_rejected({"lambda_min=2", "lambda_max=1.5"}, "must not exceed");
  expect_rejected({"lambda_max=3.1416"}, "(0, pi)");
  expect_rejected({"lambda_min=0"}, "(0, pi)");
}

}  // namespace
}  // namespace footlab::bounds
