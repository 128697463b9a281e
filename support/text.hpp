#pragma once
// Small text helpers.
#include <cstddef>
#include <string>

namespace footlab::support {

// prefix followed by i ("q" and 3 -> "q3"); appended in place, which also keeps GCC 12 from its
// false -Wrestrict on `"q" + std::to_string(i)`.
inline std::string numbered(const char* prefix, std::size_t i) {
  std::string name = prefix;
  name += std::to_string(i);
  return name;
}

}  // namespace footlab::support
