#include "reductions/jumpgrid_solve.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdlib>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

constexpr int kDirections[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// ---- The bitset solver's layout: 8 x 8 blocks ----
// The box is cut into blocks of 8 x 8 lattice points; block (bx, by) holds the points with
// x - x0 in [8 bx, 8 bx + 8) and y - y0 in [8 by, 8 by + 8), point (rx, ry) of the block at bit
// 8 ry + rx of a 64-bit word. A jump (at most 4 < 8) from a block lands in the block itself or
// in one of its 4 axis neighbours, so expanding a block's front points takes 5 word updates
// (with rows of 64 points it took 11: the row word, its two neighbours for the carries and the
// rows +-1..4). And a front that advances up to 4 points per layer crosses an 8-point block
// side in about 2 layers but a 64-point row word in about 16, so a block is on the front a few
// times, a row word about 16 times.

constexpr std::uint64_t in_every_row(std::uint64_t byte) { return byte * 0x0101010101010101ull; }

// Points of a block reached by one jump from its points f without leaving the block.
std::uint64_t jumps_within(std::uint64_t f) {
  const std::uint64_t east = ((f << 1) & in_every_row(0xFE)) | ((f << 2) & in_every_row(0xFC)) |
                             ((f << 3) & in_every_row(0xF8)) | ((f << 4) & in_every_row(0xF0));
  const std::uint64_t west = ((f >> 1) & in_every_row(0x7F)) | ((f >> 2) & in_every_row(0x3F)) |
                             ((f >> 3) & in_every_row(0x1F)) | ((f >> 4) & in_every_row(0x0F));
  const std::uint64_t north = (f << 8) | (f << 16) | (f << 24) | (f << 32);
  const std::uint64_t south = (f >> 8) | (f >> 16) | (f >> 24) | (f >> 32);
  return east | west | north | south;
}
// Points of a block reached by a jump of 1..4 from the points f of its west neighbour (+x):
// rx of the neighbour lands on rx + s - 8 when rx + s >= 8.
std::uint64_t jumps_from_west(std::uint64_t f) {
  return ((f >> 7) & in_every_row(0x01)) | ((f >> 6) & in_every_row(0x03)) | ((f >> 5) & in_every_row(0x07)) |
         ((f >> 4) & in_every_row(0x0F));
}
// ... from its east neighbour (-x): rx lands on rx - s + 8 when rx < s.
std::uint64_t jumps_from_east(std::uint64_t f) {
  return ((f << 7) & in_every_row(0x80)) | ((f << 6) & in_every_row(0xC0)) | ((f << 5) & in_every_row(0xE0)) |
         ((f << 4) & in_every_row(0xF0));
}
// ... from its south neighbour (+y, the block below) and from its north neighbour (-y).
std::uint64_t jumps_from_south(std::uint64_t f) { return (f >> 56) | (f >> 48) | (f >> 40) | (f >> 32); }
std::uint64_t jumps_from_north(std::uint64_t f) { return (f << 56) | (f << 48) | (f << 40) | (f << 32); }

// The code of BFS layer d is d mod 3, stored in two bit planes as (a, b) = (0, 1), (1, 0),
// (1, 1); (0, 0) is a free point not yet reached.
struct LayerCode {
  std::uint64_t flip_a, flip_b;  // the points with this code: (a ^ flip_a) & (b ^ flip_b)
  std::uint64_t set_a, set_b;    // written with this code: a |= bits & set_a, b |= bits & set_b
  explicit LayerCode(std::int64_t layer) {
    const int c = int(layer % 3);
    flip_a = c == 0 ? ~std::uint64_t{0} : 0;
    flip_b = c == 1 ? ~std::uint64_t{0} : 0;
    set_a = c != 0 ? ~std::uint64_t{0} : 0;
    set_b = c != 1 ? ~std::uint64_t{0} : 0;
  }
};

// The search state: 2 bits per point, the two code planes interleaved (a, b) per block so one
// cache line serves both, blocks in rows of `stride` slots with a ring of ghost blocks around
// the box (so every block has its 4 neighbours, no bounds tests in the BFS). A point is "taken"
// iff (a, b) != (0, 0): visited, or not free. Blocked points, the padding of the last block
// column and row, and the ghost ring are taken from the start (as (1, 1)), so the BFS tests
// one word, not the obstacle bitmap; the codes are read only by the backward pass, which also
// asks the grid's bitmap whether a point is free (the bitmap stays the only copy of the
// obstacles: taken-but-blocked points are never mistaken for visited ones).
class BlockCodes {
 public:
  explicit BlockCodes(const JumpGrid& grid)
      : grid_(grid),
        block_cols_(std::size_t(grid.width + 7) / 8),
        block_rows_(std::size_t(grid.height + 7) / 8),
        stride_(block_cols_ + 2),
        planes_(2 * stride_ * (block_rows_ + 2), ~std::uint64_t{0}) {
    for (std::size_t by = 0; by < block_rows_; ++by)
      for (std::size_t bx = 0; bx < block_cols_; ++bx) {
        const std::size_t s = slot(bx, by);
        planes_[2 * s] = planes_[2 * s + 1] = ~free_points(bx, by);
      }
  }

  std::size_t stride() const { return stride_; }
  std::size_t bytes() const { return planes_.size() * sizeof(std::uint64_t); }
  // Block (bx, by) of the box is slot (by + 1) * stride + bx + 1.
  std::size_t slot(std::size_t bx, std::size_t by) const { return (by + 1) * stride_ + bx + 1; }

  // Marks with code c the points of `bits` in block `slot` not taken yet; returns them.
  std::uint64_t take(std::size_t slot, std::uint64_t bits, const LayerCode& c) {
    std::uint64_t& a = planes_[2 * slot];
    std::uint64_t& b = planes_[2 * slot + 1];
    const std::uint64_t fresh = bits & ~(a | b);
    a |= fresh & c.set_a;
    b |= fresh & c.set_b;
    return fresh;
  }

  // Block slot and bit of a point of the box.
  std::pair<std::size_t, std::uint64_t> locate(const LatticePoint& p) const {
    const std::size_t x = std::size_t(p.x - grid_.x0), y = std::size_t(p.y - grid_.y0);
    return {slot(x / 8, y / 8), std::uint64_t{1} << (8 * (y % 8) + x % 8)};
  }
  // For a free point of the box: reached, with code c.
  bool has_code(const LatticePoint& p, const LayerCode& c) const {
    const auto [s, bit] = locate(p);
    return ((planes_[2 * s] ^ c.flip_a) & (planes_[2 * s + 1] ^ c.flip_b) & bit) != 0;
  }
  bool is_taken(const LatticePoint& p) const {
    const auto [s, bit] = locate(p);
    return ((planes_[2 * s] | planes_[2 * s + 1]) & bit) != 0;
  }
  // Points reached: taken and free.
  std::uint64_t visited_count() const {
    std::uint64_t n = 0;
    for (std::size_t by = 0; by < block_rows_; ++by)
      for (std::size_t bx = 0; bx < block_cols_; ++bx) {
        const std::size_t s = slot(bx, by);
        n += std::uint64_t(std::popcount((planes_[2 * s] | planes_[2 * s + 1]) & free_points(bx, by)));
      }
    return n;
  }

 private:
  // The free points of block (bx, by), read from the grid's bitmap: byte bx % 8 of word bx / 8
  // of each of its rows (rows past the box are not free).
  std::uint64_t free_points(std::size_t bx, std::size_t by) const {
    const std::size_t wpr = std::size_t(grid_.words_per_row), y = 8 * by;
    const std::size_t rows = std::min<std::size_t>(8, std::size_t(grid_.height) - y);
    const std::uint64_t* row = grid_.free.data() + y * wpr + bx / 8;
    const unsigned shift = unsigned(8 * (bx % 8));
    std::uint64_t out = 0;
    for (std::size_t r = 0; r < rows; ++r) out |= ((row[r * wpr] >> shift) & 0xFF) << (8 * r);
    return out;
  }

  const JumpGrid& grid_;
  std::size_t block_cols_, block_rows_, stride_;
  std::vector<std::uint64_t> planes_;  // a, b of slot s at 2 s, 2 s + 1
};

// Points of one block that are in the current BFS layer.
struct FrontBlock {
  std::size_t slot;
  std::uint64_t points;
};

}  // namespace

JumpSolution solve_bitset(const JumpGrid& grid, const LatticePoint& start, const LatticePoint& goal) {
  ensure(grid.is_free(start) && grid.is_free(goal), "solve_bitset: start and goal must be free points of the grid");
  const auto t0 = std::chrono::steady_clock::now();
  BlockCodes codes(grid);
  const std::size_t stride = codes.stride();
  JumpSolution solution;
  solution.stats.cells = grid.cells();

  // The front of layer d: the blocks holding points of layer d, each once, with those points,
  // sorted by slot. A layer sends every front block's points along all 16 jumps: into the block
  // itself and its west and east neighbours (the `middle` list: sorted, a block's entry merged
  // with the previous block's, which may name the same slots), into its south neighbour (the
  // `south` list) and north neighbour (`north`). These three lists are sorted by slot, so
  // merging them visits each receiving block once, in slot order: its points reached from
  // layer d, minus the taken ones (visited or not free), are exactly its points of layer d + 1
  // (every such point is free, not yet visited, and one jump from a point of layer d). They get
  // code (d + 1) mod 3 and make the next front, sorted with no sort. Each point is thus
  // expanded exactly once. The loops have no data-dependent branches: an entry is always
  // written, and the list grows only if it holds points.
  //
  // The front carries its points rather than recomputing them as "code == d mod 3": that
  // selection would also return the points of layers d - 3, d - 6, ... (harmless, as all their
  // neighbours are in layers <= d - 2 and so already visited), but also the blocked points,
  // which are stored as taken with code 2, so it would need the obstacle bitmap in the inner
  // loop. The points cost 8 bytes per front block, nothing per point of the box.
  std::vector<FrontBlock> front, next, south, middle, north;
  std::size_t front_size = 1;
  {
    const auto [s, bit] = codes.locate(start);
    front.push_back({s, codes.take(s, bit, LayerCode(0))});
  }
  constexpr std::size_t kEnd = ~std::size_t{0};
  std::uint64_t block_updates = 0;
  std::int64_t layer = 0;
  while (!codes.is_taken(goal) && front_size > 0) {
    const LayerCode then(layer + 1);
    auto reserve = [](std::vector<FrontBlock>& v, std::size_t n) {
      if (v.size() < n) v.resize(n);
    };
    reserve(south, front_size + 1), reserve(north, front_size + 1), reserve(middle, 3 * front_size + 1);
    std::size_t ns = 0, nm = 0, nn = 0;
    std::size_t previous = 0;  // the previous front block (no real slot is below 3)
    for (std::size_t i = 0; i < front_size; ++i) {
      const auto [s, f] = front[i];
      south[ns] = {s - stride, jumps_from_north(f)};  // the south neighbour receives the -y jumps
      ns += south[ns].points != 0;
      north[nn] = {s + stride, jumps_from_south(f)};
      nn += north[nn].points != 0;
      // The previous block's entries s - 2 .. s (if it is s - 1) or s - 3 .. s - 1 (if s - 2)
      // overlap this block's s - 1 .. s + 1: merge them.
      const std::size_t overlap = previous + 1 == s ? 2 : previous + 2 == s ? 1 : 0;
      const std::size_t base = nm - overlap;
      const std::uint64_t west_before = overlap >= 1 ? middle[base].points : 0;
      const std::uint64_t self_before = overlap == 2 ? middle[base + 1].points : 0;
      middle[base] = {s - 1, west_before | jumps_from_east(f)};  // the west neighbour receives -x
      middle[base + 1] = {s, self_before | jumps_within(f)};
      middle[base + 2] = {s + 1, jumps_from_west(f)};
      nm = base + 3;
      previous = s;
    }
    south[ns] = middle[nm] = north[nn] = {kEnd, 0};
    reserve(next, ns + nm + nn + 1);
    std::size_t n = 0, is = 0, im = 0, in = 0;
    while (true) {
      const std::size_t a = south[is].slot, b = middle[im].slot, c = north[in].slot;
      const std::size_t s = std::min(a, std::min(b, c));
      if (s == kEnd) break;
      const std::uint64_t reach = (a == s ? south[is].points : 0) | (b == s ? middle[im].points : 0) |
                                  (c == s ? north[in].points : 0);
      is += a == s, im += b == s, in += c == s;
      const std::uint64_t fresh = codes.take(s, reach, then);
      next[n] = {s, fresh};
      n += fresh != 0;
      ++block_updates;
    }
    front.swap(next);
    front_size = n;
    ++layer;
  }
  solution.stats.layers = std::uint64_t(layer);
  solution.stats.updates = 64 * block_updates;
  solution.stats.visited = codes.visited_count();
  std::size_t list_entries = 0;  // at most 15 F + 5 for the largest front of F blocks
  for (const auto* list : {&front, &next, &south, &middle, &north}) list_entries += list->capacity();
  solution.stats.memory_bytes =
      codes.bytes() + grid.free.size() * sizeof(std::uint64_t) + list_entries * sizeof(FrontBlock);
  if (codes.is_taken(goal)) {
    const std::int64_t distance = layer;
    solution.jumps = distance;
    // Backward pass: from the goal, step to a free neighbour whose code is that of layer d - 1.
    // Jumps are reversible, so neighbours' layers differ by at most 1: a reached neighbour with
    // code (d - 1) mod 3 is in layer d - 1 (layers d and d + 1 have other codes), one closer.
    std::vector<LatticePoint> reversed{goal};
    LatticePoint at = goal;
    for (std::int64_t d = distance; d > 0; --d) {
      const LayerCode want(d - 1);
      bool stepped = false;
      for (const auto& dir : kDirections) {
        for (int s = 1; s <= 4 && !stepped; ++s) {
          const LatticePoint p{at.x + dir[0] * s, at.y + dir[1] * s};
          if (grid.is_free(p) && codes.has_code(p, want)) at = p, stepped = true;
        }
        if (stepped) break;
      }
      ensure(stepped, "solve_bitset: backward pass found no predecessor");
      reversed.push_back(at);
    }
    ensure(at == start, "solve_bitset: backward pass did not end at the start");
    solution.path.assign(reversed.rbegin(), reversed.rend());
  }
  solution.stats.search_seconds = seconds_since(t0);
  return solution;
}

JumpSolution solve_queue(const JumpGrid& grid, const LatticePoint& start, const LatticePoint& goal) {
  ensure(grid.is_free(start) && grid.is_free(goal), "solve_queue: start and goal must be free points of the grid");
  const auto t0 = std::chrono::steady_clock::now();
  const std::int64_t w = grid.width, h = grid.height;
  std::vector<std::int32_t> dist(std::size_t(w * h), -1);
  auto index = [&](std::int64_t x, std::int64_t y) { return std::size_t((y - grid.y0) * w + (x - grid.x0)); };
  std::vector<std::size_t> queue{index(start.x, start.y)};
  dist[queue[0]] = 0;
  const std::size_t target = index(goal.x, goal.y);
  JumpSolution solution;
  solution.stats.cells = grid.cells();
  solution.stats.memory_bytes = dist.size() * sizeof(std::int32_t) + grid.free.size() * sizeof(std::uint64_t);
  for (std::size_t head = 0; head < queue.size() && dist[target] < 0; ++head) {
    const std::size_t i = queue[head];
    const LatticePoint p{grid.x0 + std::int64_t(i % std::size_t(w)), grid.y0 + std::int64_t(i / std::size_t(w))};
    for (const auto& dir : kDirections)
      for (int s = 1; s <= 4; ++s) {
        const LatticePoint q{p.x + dir[0] * s, p.y + dir[1] * s};
        ++solution.stats.updates;
        if (!grid.is_free(q)) continue;
        const std::size_t j = index(q.x, q.y);
        if (dist[j] >= 0) continue;
        dist[j] = dist[i] + 1;
        queue.push_back(j);
      }
  }
  solution.stats.visited = queue.size();
  if (dist[target] >= 0) {
    solution.jumps = dist[target];
    solution.stats.layers = std::uint64_t(dist[target]);
    std::vector<LatticePoint> reversed{goal};
    LatticePoint at = goal;
    while (!(at == start)) {
      const std::int32_t d = dist[index(at.x, at.y)];
      bool stepped = false;
      for (const auto& dir : kDirections) {
        for (int s = 1; s <= 4 && !stepped; ++s) {
          const LatticePoint p{at.x + dir[0] * s, at.y + dir[1] * s};
          if (grid.is_free(p) && dist[index(p.x, p.y)] == d - 1) at = p, stepped = true;
        }
        if (stepped) break;
      }
      ensure(stepped, "solve_queue: no predecessor");
      reversed.push_back(at);
    }
    solution.path.assign(reversed.rbegin(), reversed.rend());
  }
  solution.stats.search_seconds = seconds_since(t0);
  return solution;
}

JumpSolution solve_instance(const JumpInstance& instance, JumpSolver solver, const std::string& where,
                            std::uint64_t max_cells) {
  const auto t0 = std::chrono::steady_clock::now();
  const JumpGrid grid = rasterise(instance, where, max_cells);
  const double raster_seconds = seconds_since(t0);
  JumpSolution solution = solver == JumpSolver::bitset ? solve_bitset(grid, instance.start, instance.goal)
                                                       : solve_queue(grid, instance.start, instance.goal);
  solution.stats.raster_seconds = raster_seconds;
  return solution;
}

std::optional<std::string> path_error(const JumpInstance& instance, const std::vector<LatticePoint>& path) {
  if (path.empty()) return "the path is empty";
  if (!(path.front() == instance.start)) return "the path does not begin at the start";
  if (!(path.back() == instance.goal)) return "the path does not end at the goal";
  const ObstacleIndex obstacles(instance);
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (obstacles.blocked(path[i])) return "point " + std::to_string(i) + " is blocked";
    if (i == 0) continue;
    const __int128 dx = __int128(path[i].x) - path[i - 1].x, dy = __int128(path[i].y) - path[i - 1].y;
    const __int128 length = (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy);
    if ((dx != 0 && dy != 0) || length < 1 || length > 4)
      return "step " + std::to_string(i) + " is not a jump of 1..4 along an axis";
  }
  return std::nullopt;
}

}  // namespace footlab::reductions
