#pragma once
// Minimum number of jumps (§2.4): an exact BFS on the rasterised box. The bitset solver cuts
// the box into blocks of 8 x 8 points, one 64-bit word each, and keeps 2 bits per point: 0 =
// not reached, else the BFS layer mod 3 (blocked points are marked taken from the start, from
// the grid's bitmap, which stays the only copy of the obstacles). The codes give visited and,
// since the jump graph is undirected, a backward pass: a neighbour one layer closer to the start
// is exactly one whose code is the previous layer's. The frontier is a sorted list of the blocks
// that gained points, with those points; a layer updates each block next to it once, 64 points
// per word operation with shifts. Memory: 2 bits per point (blocks padded to 8 x 8, plus a ring
// of ghost blocks), the grid's 1 bit, and the front lists (16-byte entries, at most 15 per block
// of the largest front; docs/formats-jumpgrid.md, "Limits"). The queue solver is the plain reference (4-byte
// distance per point).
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
