#pragma once
// The lattice of a jump instance as a bitmap of free points, one bit per point, rows of 64-bit
// words (§2.4). The box is the instance's bounding box enlarged by kJumpGridMargin: a shortest
// path never needs to leave it (docs/formats-jumpgrid.md, "Why the box suffices").
#include <cstdint>
#include <string>
#include <vector>

#include "reductions/jumpgrid_instance.hpp"

namespace footlab::reductions {

// One free ring around the bounding box is enough: clamping a path into the enlarged box maps
// every jump to a jump (or to no move) between free points.
inline constexpr std::int64_t kJumpGridMargin = 1;
// Default refusal threshold: 2^33 points need about 3.2 GB for the bitset solver (3 bits per point).
inline constexpr std::uint64_t kDefaultMaxCells = std::uint64_t{1} << 33;

struct JumpGrid {
  std::int64_t x0 = 0, y0 = 0;          // lattice point of bit 0 of row 0
  std::int64_t width = 0, height = 0;   // in lattice points
  std::int64_t words_per_row = 0;
  std::vector<std::uint64_t> free;      // bit (x - x0) % 64 of word row * words_per_row + (x - x0) / 64

  std::uint64_t cells() const { return std::uint64_t(width) * std::uint64_t(height); }
  bool contains(const LatticePoint& p) const {
    return p.x >= x0 && p.y >= y0 && p.x - x0 < width && p.y - y0 < height;
  }
  std::size_t word_index(const LatticePoint& p) const {
    return std::size_t(p.y - y0) * std::size_t(words_per_row) + std::size_t((p.x - x0) >> 6);
  }
  std::uint64_t bit(const LatticePoint& p) const { return std::uint64_t{1} << ((p.x - x0) & 63); }
  bool is_free(const LatticePoint& p) const { return contains(p) && (free[word_index(p)] & bit(p)) != 0; }
};

// Rasterises the polygons row by row with exact integer crossings. A box of more than
// `max_cells` points is refused (InputError naming `where`).
JumpGrid rasterise(const JumpInstance& instance, const std::string& where = "instance",
                   std::uint64_t max_cells = kDefaultMaxCells);

// The number of lattice points of the enlarged box (may exceed 2^64: saturates).
std::uint64_t box_cells(const JumpInstance& instance);
// The same as text: the number, or "more than 2^64" where box_cells saturates.
std::string box_cells_text(const JumpInstance& instance);

}  // namespace footlab::reductions
