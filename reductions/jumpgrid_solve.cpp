#include "reductions/jumpgrid_solve.hpp"

#include <chrono>
#include <cstdlib>
#include <limits>

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

constexpr int kDirections[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

// The search state of one 64-point word, packed in 32 bytes so that one cache line serves a
// word's obstacle bits, both code planes and its frontier stamp. Code of layer d: 1 + d mod 3,
// stored as (a, b) = (0,1), (1,0), (1,1); (0,0) is unvisited.
struct alignas(32) WordState {
  std::uint64_t free = 0, a = 0, b = 0;
  std::uint32_t stamp = 0;  // == d + 1: the word is already in the frontier list of layer d + 1

  std::uint64_t visited() const { return a | b; }
  std::uint64_t with_code(int code) const {
    switch (code) {
      case 0: return ~a & b;
      case 1: return a & ~b;
      default: return a & b;
    }
  }
  void mark(std::uint64_t bits, int code) {
    if (code != 0) a |= bits;
    if (code != 1) b |= bits;
  }
};
static_assert(sizeof(WordState) == 32);

}  // namespace

JumpSolution solve_bitset(const JumpGrid& grid, const LatticePoint& start, const LatticePoint& goal) {
  ensure(grid.is_free(start) && grid.is_free(goal), "solve_bitset: start and goal must be free points of the grid");
  const auto t0 = std::chrono::steady_clock::now();
  const std::size_t words = grid.free.size(), wpr = std::size_t(grid.words_per_row);
  const std::size_t rows = std::size_t(grid.height);
  std::vector<WordState> state(words);
  for (std::size_t i = 0; i < words; ++i) state[i].free = grid.free[i];
  JumpSolution solution;
  solution.stats.cells = grid.cells();
  solution.stats.memory_bytes = words * (sizeof(WordState) + sizeof(std::uint64_t));

  std::vector<std::size_t> frontier{grid.word_index(start)}, next;
  state[frontier[0]].mark(grid.bit(start), 0);
  const std::size_t goal_word = grid.word_index(goal);
  const std::uint64_t goal_bit = grid.bit(goal);
  std::uint64_t word_ops = 0;
  std::int64_t layer = 0;
  while (!(state[goal_word].visited() & goal_bit)) {
    if (frontier.empty()) break;
    ensure(layer < std::numeric_limits<std::uint32_t>::max() - 1, "solve_bitset: more than 2^32 BFS layers");
    const int code = int(layer % 3), next_code = int((layer + 1) % 3);
    const std::uint32_t next_stamp = std::uint32_t(layer + 1);
    next.clear();
    auto push = [&](std::size_t target, std::uint64_t bits) {
      ++word_ops;
      if (!bits) return;  // a carry word with nothing to receive: no memory touched
      WordState& t = state[target];
      bits &= t.free & ~t.visited();
      if (!bits) return;
      t.mark(bits, next_code);
      if (t.stamp != next_stamp) {
        t.stamp = next_stamp;
        next.push_back(target);
      }
    };
    for (const std::size_t i : frontier) {
      // Points of this layer (and possibly of layer - 3, 6, ..., whose neighbours are all
      // visited already, so re-expanding them adds nothing).
      const std::uint64_t f = state[i].with_code(code);
      if (!f) continue;
      const std::size_t row = i / wpr, col = i % wpr;
      push(i, (f << 1) | (f << 2) | (f << 3) | (f << 4) | (f >> 1) | (f >> 2) | (f >> 3) | (f >> 4));
      if (col + 1 < wpr) push(i + 1, (f >> 63) | (f >> 62) | (f >> 61) | (f >> 60));
      if (col > 0) push(i - 1, (f << 63) | (f << 62) | (f << 61) | (f << 60));
      for (std::size_t s = 1; s <= 4; ++s) {
        if (row + s < rows) push(i + s * wpr, f);
        if (row >= s) push(i - s * wpr, f);
      }
    }
    frontier.swap(next);
    ++layer;
  }
  solution.stats.layers = std::uint64_t(layer);
  solution.stats.updates = 64 * word_ops;
  for (std::size_t i = 0; i < words; ++i) solution.stats.visited += std::uint64_t(__builtin_popcountll(state[i].visited()));
  if (state[goal_word].visited() & goal_bit) {
    const std::int64_t distance = layer;
    solution.jumps = distance;
    // Backward pass: from the goal, step to a neighbour whose code is that of the previous
    // layer. Neighbours' layers differ by at most 1, so that neighbour is exactly one closer.
    std::vector<LatticePoint> reversed{goal};
    LatticePoint at = goal;
    for (std::int64_t d = distance; d > 0; --d) {
      const int want = int((d - 1) % 3);
      bool stepped = false;
      for (const auto& dir : kDirections) {
        for (int s = 1; s <= 4 && !stepped; ++s) {
          const LatticePoint p{at.x + dir[0] * s, at.y + dir[1] * s};
          if (!grid.is_free(p)) continue;
          if (state[grid.word_index(p)].with_code(want) & grid.bit(p)) at = p, stepped = true;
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
