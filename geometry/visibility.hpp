#pragma once
// The Euclidean shortest path of the disk centre among the shrunk obstacles (§6.1): a reduced
// visibility graph over the start, the goal and the sharp corners of every P'(ρ), searched
// with A* (straight-line heuristic); edges are tested lazily when their tail is expanded.
#include <cstddef>
#include <vector>

#include "geometry/environment.hpp"
#include "geometry/shrunk.hpp"

namespace footlab::geometry {

struct ShortestPathResult {
  bool found = false;
  std::vector<Vec2> path;  // start, corners..., goal
  double length = 0;
  std::size_t nodes = 0;             // start + goal + corners
  std::size_t edges_tested = 0;      // visibility tests performed
  std::size_t nodes_expanded = 0;
};

std::vector<ShrunkObstacle> shrink_all(const Environment& env, double radius);

// True iff [a, b] avoids the interior of every shrunk obstacle.
bool segment_clear_all(const std::vector<ShrunkObstacle>& obstacles, Vec2 a, Vec2 b);

ShortestPathResult shortest_disk_path(const std::vector<ShrunkObstacle>& obstacles, Vec2 start, Vec2 goal);

// The full visibility graph (all corner pairs, for the benchmark and the tests): adjacency lists.
std::vector<std::vector<std::size_t>> visibility_graph(const std::vector<ShrunkObstacle>& obstacles,
                                                       const std::vector<Vec2>& extra_points);

}  // namespace footlab::geometry
