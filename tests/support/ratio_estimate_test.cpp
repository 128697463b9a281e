#include <gtest/gtest.h>

#include <cmath>

#include "support/ratio_estimate.hpp"

using namespace footlab::support;

TEST(RatioEstimate, StudentQuantiles) {
  EXPECT_DOUBLE_EQ(student_t_975(1), 12.706);
  EXPECT_DOUBLE_EQ(student_t_975(9), 2.262);
  EXPECT_DOUBLE_EQ(student_t_975(5000), 1.960);
  EXPECT_GT(student_t_975(2), student_t_975(3));
}

TEST(RatioEstimate, MeanInterval) {
  const Estimate e = mean_estimate({1, 2, 3});
  EXPECT_DOUBLE_EQ(e.value, 2);
  EXPECT_NEAR(e.hi - e.value, 4.303 / std::sqrt(3.0), 1e-12);  // sd 1, 2 degrees of freedom
  EXPECT_NEAR(e.value - e.lo, e.hi - e.value, 1e-12);
  const Estimate one = mean_estimate({4});
  EXPECT_EQ(one.lo, 4);
  EXPECT_EQ(one.hi, 4);
}

// A load that slows both contenders of a round alike cancels in the paired ratio: a = 2 b in every
// round, b varying tenfold, gives 2 exactly; the same values unpaired (shuffled) do not.
TEST(RatioEstimate, PairingCancelsWhatARoundShares) {
  const std::vector<double> b = {0.1, 1.0, 0.3, 0.7}, a = {0.2, 2.0, 0.6, 1.4};
  const Estimate paired = paired_ratio(a, b);
  EXPECT_NEAR(paired.value, 2, 1e-12);
  EXPECT_NEAR(paired.hi - paired.lo, 0, 1e-12);
  const Estimate shuffled = paired_ratio({2.0, 0.2, 1.4, 0.6}, b);
  EXPECT_NEAR(shuffled.value, 2, 1e-12);
  EXPECT_GT(shuffled.hi - shuffled.lo, 1.0);
  EXPECT_EQ(above(paired, 1.1), Decision::yes);
  EXPECT_EQ(above(shuffled, 1.1), Decision::undecided);
}

TEST(RatioEstimate, GroupMeansByHand) {
  // Means 2 and 6 against 1 and 3: ratio 2; variance of the numerator's sum 2/2 + 2/2 = 2, of the
  // denominator's 0; 4 degrees of freedom.
  const Estimate e = ratio_of_group_means({{1, 3}, {5, 7}}, {{1, 1}, {3, 3}});
  EXPECT_DOUBLE_EQ(e.value, 2);
  EXPECT_NEAR(e.hi - e.value, 2.776 * std::sqrt(2.0) / 4, 1e-12);
  EXPECT_EQ(e.samples, 8u);
  EXPECT_EQ(above(e, 0.9), Decision::yes);
  EXPECT_EQ(above(e, 3.0), Decision::no);
  EXPECT_EQ(above(e, 2.5), Decision::undecided);
  EXPECT_STREQ(to_string(Decision::undecided), "undecided");
  EXPECT_THROW(ratio_of_group_means({{1}}, {{1, 2}}), std::exception);
}
