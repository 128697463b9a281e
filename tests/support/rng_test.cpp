#include <gtest/gtest.h>

#include <set>

#include "support/parallel.hpp"
#include "support/rng.hpp"

using footlab::support::derive_seed;
using footlab::support::Rng;

TEST(Rng, SameSeedSameSequenceOtherSeedOtherSequence) {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next();
    EXPECT_EQ(x, b.next());
    differs = differs || x != c.next();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, BoundedDrawsStayInRangeAndCoverIt) {
  Rng r(1);
  std::set<std::int64_t> seen;
  for (int i = 0; i < 10000; ++i) {
    const auto v = r.between(-3, 3);
    ASSERT_GE(v, -3);
    ASSERT_LE(v, 3);
    seen.insert(v);
    const double u = r.uniform(2.0, 5.0);
    ASSERT_GE(u, 2.0);
    ASSERT_LT(u, 5.0);
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(Rng, UniformMeanIsNearOneHalf) {
  Rng r(3);
  double sum = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) sum += r.uniform();
  EXPECT_NEAR(sum / n, 0.5, 0.005);
}

TEST(Parallel, ResultsDoNotDependOnTheThreadCount) {
  auto run = [](int jobs) {
    std::vector<std::uint64_t> out(500);
    footlab::support::parallel_for(out.size(), jobs, [&](size_t i) {
      Rng r(derive_seed(99, i));
      out[i] = r.next() ^ r.next();
    });
    return out;
  };
  EXPECT_EQ(run(1), run(2));
  EXPECT_EQ(run(1), run(7));
}

TEST(Parallel, RethrowsTheErrorOfTheLowestIndex) {
  try {
    footlab::support::parallel_for(100, 4, [](size_t i) {
      if (i == 10 || i == 60) throw std::runtime_error("item " + std::to_string(i));
    });
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "item 10");
  }
}
