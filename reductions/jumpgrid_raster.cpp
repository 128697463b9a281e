#include "reductions/jumpgrid_raster.hpp"

#include <algorithm>
#include <limits>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {
using i128 = __int128;

// x = whole + remainder / denominator with 0 <= remainder < denominator: an exact crossing.
struct Crossing {
  std::int64_t whole;
  std::int64_t remainder, denominator;
  std::int64_t floor() const { return whole; }
  std::int64_t ceil() const { return whole + (remainder > 0); }
  friend bool operator<(const Crossing& a, const Crossing& b) {
    if (a.whole != b.whole) return a.whole < b.whole;
    return i128(a.remainder) * b.denominator < i128(b.remainder) * a.denominator;
  }
};

// Crossing of the edge (a, b), a.y != b.y, with the row y.
Crossing crossing(LatticePoint a, LatticePoint b, std::int64_t y) {
  if (a.y > b.y) std::swap(a, b);
  const std::int64_t den = b.y - a.y;
  const i128 num = i128(y - a.y) * i128(b.x - a.x);
  i128 q = num / den, r = num % den;
  if (r < 0) r += den, q -= 1;
  return {a.x + std::int64_t(q), std::int64_t(r), den};
}

void clear_run(JumpGrid& grid, std::int64_t row, std::int64_t lo, std::int64_t hi) {
  lo = std::max(lo - grid.x0, std::int64_t{0});
  hi = std::min(hi - grid.x0, grid.width - 1);
  if (lo > hi) return;
  std::uint64_t* words = grid.free.data() + std::size_t(row) * std::size_t(grid.words_per_row);
  const std::int64_t wlo = lo >> 6, whi = hi >> 6;
  const std::uint64_t lo_mask = ~std::uint64_t{0} << (lo & 63);
  const std::uint64_t hi_mask = ~std::uint64_t{0} >> (63 - (hi & 63));
  if (wlo == whi) {
    words[wlo] &= ~(lo_mask & hi_mask);
    return;
  }
  words[wlo] &= ~lo_mask;
  for (std::int64_t w = wlo + 1; w < whi; ++w) words[w] = 0;
  words[whi] &= ~hi_mask;
}

// Clears the points of row y inside or on the polygon: closed intervals between paired crossings
// (half-open rule on y), plus horizontal edges and vertices lying on the row.
void clear_polygon_row(JumpGrid& grid, const LatticePolygon& polygon, std::int64_t y, std::vector<Crossing>& crossings) {
  const std::int64_t row = y - grid.y0;
  crossings.clear();
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const LatticePoint &a = polygon[i], &b = polygon[(i + 1) % n];
    if (a.y == y) clear_run(grid, row, a.x, a.x);
    if (a.y == b.y) {
      if (a.y == y) clear_run(grid, row, std::min(a.x, b.x), std::max(a.x, b.x));
    } else if ((a.y <= y) != (b.y <= y)) {
      crossings.push_back(crossing(a, b, y));
    }
  }
  std::sort(crossings.begin(), crossings.end());
  ensure(crossings.size() % 2 == 0, "rasterise: odd number of crossings of a simple polygon");
  for (std::size_t i = 0; i + 1 < crossings.size(); i += 2)
    clear_run(grid, row, crossings[i].ceil(), crossings[i + 1].floor());
}

struct EnlargedBox {
  i128 xlo, ylo, width, height;
};

EnlargedBox enlarged_box(const JumpInstance& instance) {
  const LatticeBox b = instance_box(instance);
  return {i128(b.xlo) - kJumpGridMargin, i128(b.ylo) - kJumpGridMargin, i128(b.xhi) - b.xlo + 1 + 2 * kJumpGridMargin,
          i128(b.yhi) - b.ylo + 1 + 2 * kJumpGridMargin};
}

}  // namespace

std::uint64_t box_cells(const JumpInstance& instance) {
  const EnlargedBox box = enlarged_box(instance);
  // Each side is below 2^65; saturate instead of forming a product beyond 2^64.
  const i128 saturated = std::numeric_limits<std::uint64_t>::max();
  if (box.width > saturated / box.height) return std::uint64_t(saturated);
  return std::uint64_t(box.width * box.height);
}

std::string box_cells_text(const JumpInstance& instance) {
  const std::uint64_t cells = box_cells(instance);
  return cells == std::numeric_limits<std::uint64_t>::max() ? std::string("more than 2^64") : std::to_string(cells);
}

JumpGrid rasterise(const JumpInstance& instance, const std::string& where, std::uint64_t max_cells) {
  const EnlargedBox box = enlarged_box(instance);
  const std::uint64_t cells = box_cells(instance);
  if (cells > max_cells)
    throw InputError(where, "the instance's box (bounding box enlarged by 1) has " + box_cells_text(instance) +
                                " lattice points, more than the solver's limit of " + std::to_string(max_cells));
  JumpGrid grid;
  grid.x0 = std::int64_t(box.xlo), grid.y0 = std::int64_t(box.ylo);
  grid.width = std::int64_t(box.width), grid.height = std::int64_t(box.height);
  grid.words_per_row = (grid.width + 63) / 64;
  grid.free.assign(std::size_t(grid.words_per_row) * std::size_t(grid.height), ~std::uint64_t{0});
  if (grid.width % 64 != 0) {
    const std::uint64_t last = ~std::uint64_t{0} >> (64 - grid.width % 64);
    for (std::int64_t r = 0; r < grid.height; ++r) grid.free[std::size_t(r + 1) * grid.words_per_row - 1] = last;
  }
  // Row sweep over polygons sorted by their lowest row.
  std::vector<std::size_t> order(instance.polygons.size());
  std::vector<std::pair<std::int64_t, std::int64_t>> span(instance.polygons.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    order[i] = i;
    auto [lo, hi] = std::minmax_element(instance.polygons[i].begin(), instance.polygons[i].end(),
                                        [](const LatticePoint& a, const LatticePoint& b) { return a.y < b.y; });
    span[i] = {lo->y, hi->y};
  }
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return span[a].first < span[b].first; });
  std::vector<std::size_t> active;
  std::vector<Crossing> crossings;
  std::size_t next = 0;
  for (std::int64_t y = grid.y0; y < grid.y0 + grid.height; ++y) {
    while (next < order.size() && span[order[next]].first <= y) active.push_back(order[next++]);
    std::erase_if(active, [&](std::size_t i) { return span[i].second < y; });
    for (std::size_t i : active) clear_polygon_row(grid, instance.polygons[i], y, crossings);
  }
  return grid;
}

}  // namespace footlab::reductions
