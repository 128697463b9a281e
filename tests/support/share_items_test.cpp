// support::share_items and map_items: results travel exactly (CBOR), an item's error reaches the
// caller with the lowest failing index, and the thread count changes nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "support/claim.hpp"

namespace {

using footlab::support::ClaimContext;
using footlab::support::Json;

struct Item {
  double value = 0;
  std::string name;
};
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Item, value, name)

ClaimContext context(int jobs) {
  ClaimContext ctx;
  ctx.jobs = jobs;
  ctx.progress = false;
  return ctx;
}

}  // namespace

TEST(ShareItems, ResultsTravelExactlyWhateverTheThreadCount) {
  auto item = [](std::size_t i) {
    if (i == 3) return Item{-std::numeric_limits<double>::infinity(), "out of reach"};
    return Item{std::nextafter(1.0 / 3.0 + static_cast<double>(i), 2.0), "item " + std::to_string(i)};
  };
  for (int jobs : {1, 4}) {
    const auto items = footlab::support::map_items<Item>(context(jobs), "items", 50, item);
    ASSERT_EQ(items.size(), 50u);
    for (std::size_t i = 0; i < items.size(); ++i) {
      EXPECT_EQ(items[i].value, item(i).value) << i;  // bit for bit, -inf included
      EXPECT_EQ(items[i].name, item(i).name) << i;
    }
  }
}

TEST(ShareItems, TheLowestFailingItemIsReportedAfterTheOthersRan) {
  std::atomic<int> ran{0};
  auto item = [&](std::size_t i) -> double {
    ++ran;
    if (i == 7 || i == 20) throw std::invalid_argument("item " + std::to_string(i) + " failed");
    return static_cast<double>(i);
  };
  try {
    footlab::support::map_items<double>(context(3), "items", 30, item);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()), "item 7 failed");
  }
  EXPECT_EQ(ran.load(), 30);
}
