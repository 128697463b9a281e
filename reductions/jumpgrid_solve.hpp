#pragma once
// Minimum number of jumps (§2.4): an exact BFS on the rasterised box. The bitset solver keeps
// 2 bits per point (0 = unvisited, else 1 + BFS layer mod 3), which give visited, the frontier
// and, since the jump graph is undirected, a backward pass: a neighbour one layer closer to
// the start is exactly one whose code is the previous layer's. The frontier is a list of words;
// it expands 64 points per word operation with shifts. Per point: those 2 bits, a copy of the
// obstacle bit and half a bit of frontier stamp and padding (4 bits), plus the grid's 1 bit.
// The queue solver is the plain reference (4-byte distance per point).
#include <cstdint>
#include <optional>
#include <vector>

#include "reductions/jumpgrid_raster.hpp"

namespace footlab::reductions {

struct JumpSearchStats {
  std::uint64_t cells = 0;         // lattice points of the box
  std::uint64_t visited = 0;       // points reached
  std::uint64_t updates = 0;       // point updates: 64 per word operation, or one per neighbour test
  std::uint64_t layers = 0;        // BFS layers expanded
  std::uint64_t memory_bytes = 0;  // of the search state (obstacle bitmap included)
  double raster_seconds = 0, search_seconds = 0;
};

struct JumpSolution {
  std::optional<std::int64_t> jumps;  // nullopt: the goal is unreachable
  std::vector<LatticePoint> path;     // start .. goal, one point per landing
  JumpSearchStats stats;
};

JumpSolution solve_bitset(const JumpGrid& grid, const LatticePoint& start, const LatticePoint& goal);
JumpSolution solve_queue(const JumpGrid& grid, const LatticePoint& start, const LatticePoint& goal);

enum class JumpSolver { bitset, queue };

// Rasterises then searches; stats include the rasterisation time.
JumpSolution solve_instance(const JumpInstance& instance, JumpSolver solver = JumpSolver::bitset,
                            const std::string& where = "instance", std::uint64_t max_cells = kDefaultMaxCells);

// The independent checker: an empty optional if `path` goes from start to goal by jumps of 1..4
// along an axis, every landing point free by the exact point-in-polygon test; else the reason.
std::optional<std::string> path_error(const JumpInstance& instance, const std::vector<LatticePoint>& path);

}  // namespace footlab::reductions
