#include <gtest/gtest.h>

#include <string>

#include "support/timing.hpp"

using namespace footlab::support;

TEST(Timing, WithinTenPercentIsATie) {
  EXPECT_EQ(compare_timings(1.0, 1.1), TimingOrder::tie);
  EXPECT_EQ(compare_timings(1.1, 1.0), TimingOrder::tie);
  EXPECT_EQ(compare_timings(1.0, 1.2), TimingOrder::faster);
  EXPECT_EQ(compare_timings(1.2, 1.0), TimingOrder::slower);
  EXPECT_EQ(compare_timings(0.0, 0.0), TimingOrder::tie);
  EXPECT_TRUE(not_slower(1.05, 1.0));
  EXPECT_FALSE(not_slower(1.5, 1.0));
  EXPECT_EQ(compare_timings(1.0, 1.4, 0.5), TimingOrder::tie);
  EXPECT_STREQ(to_string(TimingOrder::tie), "tie");
}

TEST(Timing, InterleavedRoundsRunEveryContenderEveryRoundInOrder) {
  std::string order;
  volatile double sink = 0;
  const auto t = interleaved_cpu_seconds(3, {[&] { order += 'a'; },
                                             [&] {
                                               order += 'b';
                                               for (int i = 0; i < 2000000; ++i) sink = sink + i;
                                             }});
  EXPECT_EQ(order, "ababab");
  ASSERT_EQ(t.size(), 2u);
  EXPECT_GE(t[0], 0);
  EXPECT_GT(t[1], t[0]);  // the busy contender costs more CPU than the empty one
}
