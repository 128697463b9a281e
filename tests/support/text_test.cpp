#include "support/text.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace footlab::support {
namespace {

TEST(FormatMeasured, ThreeSignificantFiguresInPlainNotation) {
  EXPECT_EQ(format_measured(0.002073468), "0.00207");
  EXPECT_EQ(format_measured(15.002455), "15.0");
  EXPECT_EQ(format_measured(1.5), "1.50");
  EXPECT_EQ(format_measured(-0.0123456), "-0.0123");
  EXPECT_EQ(format_measured(0.001), "0.00100");
}

TEST(FormatMeasured, LargeValuesKeepTheirIntegerDigits) {
  EXPECT_EQ(format_measured(2986.6649078459764), "2987");
  EXPECT_EQ(format_measured(123.4), "123");
  EXPECT_EQ(format_measured(5449074.0), "5449074");
}

TEST(FormatMeasured, RoundingCarriesIntoTheNextDecade) {
  EXPECT_EQ(format_measured(9.996), "10.0");
  EXPECT_EQ(format_measured(0.09996), "0.100");
  EXPECT_EQ(format_measured(99.96), "100");
}

TEST(FormatMeasured, TinyAndHugeValuesInExponentForm) {
  EXPECT_EQ(format_measured(4.2e-7), "4.20e-7");
  EXPECT_EQ(format_measured(-1.23456e-12), "-1.23e-12");
  EXPECT_EQ(format_measured(3.1e20), "3.10e+20");
}

TEST(FormatMeasured, DigitsAndSpecialValues) {
  EXPECT_EQ(format_measured(3.14159265, 5), "3.1416");
  EXPECT_EQ(format_measured(0.0), "0");
  EXPECT_EQ(format_measured(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_measured(std::nan("")), "nan");
}

}  // namespace
}  // namespace footlab::support
