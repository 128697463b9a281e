#include "planners/discrete/exact_edge.hpp"

#include <bit>
#include <cstdint>

namespace footlab::planners::discrete {

std::size_t ExactEdgeHash::operator()(const ExactEdge& e) const {
  auto mix = [](std::uint64_t h, std::uint64_t v) {
    h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
    return h * 0xff51afd7ed558ccdull;
  };
  std::uint64_t h = mix(static_cast<std::uint64_t>(e.foot), e.transition);
  for (double v : {e.x, e.y, e.theta_deg}) h = mix(h, std::bit_cast<std::uint64_t>(v));
  return h;
}

}  // namespace footlab::planners::discrete
