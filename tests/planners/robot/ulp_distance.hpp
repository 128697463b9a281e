#pragma once
// Distance in representable doubles, for the accuracy tests of the polynomial approximations.
#include <bit>
#include <cstdint>
#include <cstdlib>

namespace footlab::planners::robot::testing {

// How many representable doubles lie between a and b (same sign assumed).
inline std::int64_t steps_between(double a, double b) {
  return std::llabs(std::bit_cast<std::int64_t>(a) - std::bit_cast<std::int64_t>(b));
}

}  // namespace footlab::planners::robot::testing
