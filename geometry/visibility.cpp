#include "geometry/visibility.hpp"

#include <algorithm>
#include <limits>
#include <queue>

namespace footlab::geometry {

namespace {

struct Node {
  Vec2 point;
  const ShrunkCorner* corner = nullptr;  // null for start and goal
};

std::vector<Node> collect_nodes(const std::vector<ShrunkObstacle>& obstacles, const std::vector<Vec2>& extra) {
  std::vector<Node> nodes;
  for (Vec2 p : extra) nodes.push_back({p, nullptr});
  for (const auto& o : obstacles)
    for (const auto& c : o.corners) nodes.push_back({c.point, &c});
  return nodes;
}

bool edge_allowed(const std::vector<ShrunkObstacle>& obstacles, const Node& from, const Node& to) {
  Vec2 u = normalized(to.point - from.point);
  if (from.corner && !tangent_at(*from.corner, u)) return false;
  if (to.corner && !tangent_at(*to.corner, u)) return false;
  return segment_clear_all(obstacles, from.point, to.point);
}

}  // namespace

std::vector<ShrunkObstacle> shrink_all(const Environment& env, double radius) {
  std::vector<ShrunkObstacle> result;
  result.reserve(env.polygons.size());
  for (const auto& p : env.polygons) result.push_back(shrink(p, radius));
  return result;
}

bool segment_clear_all(const std::vector<ShrunkObstacle>& obstacles, Vec2 a, Vec2 b) {
  for (const auto& o : obstacles)
    if (!segment_clear(o, a, b)) return false;
  return true;
}

ShortestPathResult shortest_disk_path(const std::vector<ShrunkObstacle>& obstacles, Vec2 start, Vec2 goal) {
  auto nodes = collect_nodes(obstacles, {start, goal});
  ShortestPathResult result;
  result.nodes = nodes.size();
  const size_t n = nodes.size();
  std::vector<double> g(n, std::numeric_limits<double>::infinity());
  std::vector<size_t> parent(n, n);
  std::vector<char> closed(n, 0);
  using Entry = std::pair<double, size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  g[0] = 0;
  open.push({distance(start, goal), 0});
  while (!open.empty()) {
    auto [f, i] = open.top();
    open.pop();
    if (closed[i]) continue;
    closed[i] = 1;
    ++result.nodes_expanded;
    if (i == 1) break;
    for (size_t j = 0; j < n; ++j) {
      if (closed[j] || j == i) continue;
      double cand = g[i] + distance(nodes[i].point, nodes[j].point);
      if (cand >= g[j]) continue;
      ++result.edges_tested;
      if (!edge_allowed(obstacles, nodes[i], nodes[j])) continue;
      g[j] = cand;
      parent[j] = i;
      open.push({cand + distance(nodes[j].point, goal), j});
    }
  }
  if (!closed[1]) return result;
  result.found = true;
  result.length = g[1];
  for (size_t k = 1; k != n; k = parent[k]) {
    result.path.push_back(nodes[k].point);
    if (k == 0) break;
  }
  std::reverse(result.path.begin(), result.path.end());
  return result;
}

std::vector<std::vector<size_t>> visibility_graph(const std::vector<ShrunkObstacle>& obstacles,
                                                  const std::vector<Vec2>& extra_points) {
  auto nodes = collect_nodes(obstacles, extra_points);
  std::vector<std::vector<size_t>> adjacency(nodes.size());
  for (size_t i = 0; i < nodes.size(); ++i)
    for (size_t j = i + 1; j < nodes.size(); ++j)
      if (edge_allowed(obstacles, nodes[i], nodes[j])) {
        adjacency[i].push_back(j);
        adjacency[j].push_back(i);
      }
  return adjacency;
}

}  // namespace footlab::geometry
