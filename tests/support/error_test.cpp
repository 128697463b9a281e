// ensure() builds its message only when it throws.
#include <gtest/gtest.h>

#include <string>

#include "support/error.hpp"

using footlab::ensure;
using footlab::InternalError;

TEST(Ensure, AMessageMadeOfValuesIsMadeOnlyWhenItThrows) {
  int made = 0;
  auto message = [&] {
    ++made;
    return "row of " + std::to_string(3) + " cells";
  };
  ensure(true, message);
  EXPECT_EQ(made, 0);
  try {
    ensure(false, message);
    FAIL() << "did not throw";
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "row of 3 cells");
  }
  EXPECT_EQ(made, 1);
}

TEST(Ensure, LiteralsAndStringsGiveTheirText) {
  EXPECT_NO_THROW(ensure(true, "never"));
  EXPECT_NO_THROW(ensure(true, std::string("never")));
  try {
    ensure(false, "a literal");
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "a literal");
  }
  try {
    ensure(false, std::string("a string"));
    FAIL();
  } catch (const InternalError& e) {
    EXPECT_STREQ(e.what(), "a string");
  }
}

