#pragma once
// A transition from an exact footprint (its coordinates' bits), as a hash key: what a check of
// it answers does not change, so its verdict can be remembered.
#include <cstddef>
#include <unordered_map>

#include "planners/scene/scene.hpp"

namespace footlab::planners::discrete {

struct ExactEdge {
  robot::Side foot;
  double x, y, theta_deg;
  std::size_t transition;
  bool operator==(const ExactEdge&) const = default;
  static ExactEdge of(const scene::Footprint& f, std::size_t t) { return {f.foot, f.x, f.y, f.theta_deg, t}; }
};

struct ExactEdgeHash {
  std::size_t operator()(const ExactEdge& e) const;
};

template <class Value>
using ExactEdgeMap = std::unordered_map<ExactEdge, Value, ExactEdgeHash>;

}  // namespace footlab::planners::discrete
