#include "geometry/flea.hpp"

#include <algorithm>
#include <cmath>
#include <deque>

#include "geometry/exact_predicates.hpp"
#include "geometry/visibility.hpp"
#include "support/error.hpp"

namespace footlab::geometry {

namespace {

// A polyline parametrized by arc length.
struct ArcLengthPath {
  std::vector<Vec2> points;
  std::vector<double> cumulative;
  explicit ArcLengthPath(std::vector<Vec2> p) : points(std::move(p)) {
    cumulative.push_back(0);
    for (size_t i = 1; i < points.size(); ++i) cumulative.push_back(cumulative.back() + distance(points[i - 1], points[i]));
  }
  double length() const { return cumulative.back(); }
  Vec2 at(double s) const {
    if (s <= 0) return points.front();
    if (s >= length()) return points.back();
    size_t k = std::upper_bound(cumulative.begin(), cumulative.end(), s) - cumulative.begin() - 1;
    double seg = cumulative[k + 1] - cumulative[k];
    double t = seg > 0 ? (s - cumulative[k]) / seg : 0;
    return points[k] + t * (points[k + 1] - points[k]);
  }
};

bool free_double(const Environment& env, Vec2 p) {
  for (const auto& poly : env.polygons) {
    if (p.x < poly.lo.x - 1e-9 || p.x > poly.hi.x + 1e-9 || p.y < poly.lo.y - 1e-9 || p.y > poly.hi.y + 1e-9) continue;
    if (inside_polygon(poly, p) || boundary_distance(poly, p) < 1e-12) return false;
  }
  return true;
}

// A collision-free flea configuration in the disk centred at c: c itself when free, else the
// point of the boundary of the obstacle holding c nearest to c, pushed out by `push`.
Vec2 witness_point(const Environment& env, Vec2 c, double push) {
  if (free_double(env, c) && point_free(env, exact(c))) return c;
  for (const auto& poly : env.polygons) {
    if (c.x < poly.lo.x - 1e-9 || c.x > poly.hi.x + 1e-9 || c.y < poly.lo.y - 1e-9 || c.y > poly.hi.y + 1e-9) continue;
    bool inside = inside_polygon(poly, c);
    if (!inside && boundary_distance(poly, c) >= 1e-12) continue;
    const auto& v = poly.vertices;
    double best = 1e300;
    Vec2 nearest{}, out{};
    for (size_t i = 0; i < v.size(); ++i) {
      Vec2 a = v[i], u = v[(i + 1) % v.size()] - a;
      double t = std::clamp(dot(c - a, u) / dot(u, u), 0.0, 1.0);
      Vec2 q = a + t * u;
      double d = distance(c, q);
      if (d < best) {
        best = d;
        nearest = q;
        // Outward: along the outer normal on an edge's interior, away from c at a vertex.
        Vec2 normal_out = -1.0 * normalized(perp_left(u));
        out = (t > 0 && t < 1) || d == 0 ? normal_out : normalized(q - c);
      }
    }
    for (double eta = push; eta > push * 1e-6; eta /= 8) {
      Vec2 w = nearest + eta * out;
      if (point_free(env, exact(w))) return w;
    }
  }
  return c;  // no witness found: the exact checker will reject the plan
}

std::vector<CoverPiece> build_cover(const Environment& env, const std::vector<Vec2>& path, double radius, double push) {
  std::vector<CoverPiece> cover;
  for (size_t k = 0; k + 1 < path.size(); ++k) {
    Vec2 a = path[k], d = path[k + 1] - path[k];
    double t = 0;
    while (true) {
      Vec2 c = a + t * d;
      Vec2 w = witness_point(env, c, push);
      // Largest t1 with |a + t1 d - w| <= radius (shrunk a little for rounding).
      double r = radius * (1 - 1e-9);
      Vec2 q = a - w;
      double A = dot(d, d), B = dot(q, d), C = dot(q, q) - r * r;
      double disc = B * B - A * C;
      double t1 = disc >= 0 && A > 0 ? (-B + std::sqrt(disc)) / A : t;
      t1 = std::min(1.0, t1);
      ensure(t1 > t, [&] {
        return "flea: cannot certify the disk path near (" + std::to_string(c.x) + ", " + std::to_string(c.y) + ")";
      });
      cover.push_back({k, t, t1, w});
      if (t1 >= 1.0) break;
      t = t1;
    }
  }
  return cover;
}

std::vector<Vec2> greedy_jumps(const Environment& env, const ArcLengthPath& path, const Rational& l_max_q,
                               double radius, double push) {
  const Rational l2 = l_max_q * l_max_q;
  const Vec2 goal = path.points.back();
  std::vector<Vec2> jumps{path.points.front()};
  RationalPoint f = env.start;  // the exact landing point (the start is the environment's rational)
  double s_cur = 0;
  // A free point of the disk s(t) within one jump of f, decided exactly.
  auto reachable = [&](double s) {
    Vec2 c = path.at(s);
    Vec2 w = witness_point(env, c, push);
    return distance(w, c) <= radius && squared_distance(exact(w), f) <= l2 && point_free(env, exact(w));
  };
  for (size_t guard = 0; guard < 1000000; ++guard) {
    if (squared_distance(f, env.goal) <= l2) {
      jumps.push_back(goal);
      return jumps;
    }
    double lo = s_cur, hi = path.length();
    for (int it = 0; it < 60; ++it) {
      double mid = 0.5 * (lo + hi);
      (reachable(mid) ? lo : hi) = mid;
    }
    if (lo - s_cur < 1e-6 * radius) {
      // The witness jumped (nearest-boundary points are discontinuous across the medial axis):
      // walk forward in small steps instead.
      double s = s_cur;
      while (s + radius / 64 <= path.length() && reachable(s + radius / 64)) s += radius / 64;
      lo = s;
    }
    ensure(lo > s_cur, [&] { return "flea: the greedy conversion is stuck at arc length " + std::to_string(s_cur); });
    jumps.push_back(witness_point(env, path.at(lo), push));
    f = exact(jumps.back());
    s_cur = lo;
  }
  throw InternalError("flea: the greedy conversion did not terminate");
}

}  // namespace

FleaPlan plan_flea(const Environment& env, const Rational& l_max, const FleaOptions& options) {
  ensure(l_max > 0, "plan_flea: l_max must be positive");
  FleaPlan plan;
  plan.l_max = l_max;
  const double radius = to_double(l_max) / 2;
  const Vec2 start = env.start_d(), goal = env.goal_d();
  auto exact_obstacles = shrink_all(env, radius);
  auto bound = shortest_disk_path(exact_obstacles, start, goal);
  if (!bound.found) return plan;
  plan.lower_bound_length = bound.length;
  plan.lower_bound_jumps = static_cast<size_t>(std::ceil(bound.length / to_double(l_max) - 1e-9));
  auto obstacles = shrink_all(env, radius * (1 - options.margin));
  auto sp = shortest_disk_path(obstacles, start, goal);
  plan.graph_nodes = sp.nodes;
  plan.edges_tested = sp.edges_tested;
  if (!sp.found) return plan;
  plan.found = true;
  plan.disk_path = sp.path;
  plan.length = sp.length;
  const double push = radius * options.margin * 1e-2;
  plan.cover = build_cover(env, sp.path, radius, push);
  plan.jumps = greedy_jumps(env, ArcLengthPath(sp.path), l_max, radius, push);
  return plan;
}

namespace {
// The exact landing point i: the start and the goal are the environment's own rationals (the
// doubles printed for them are their roundings), the others the doubles themselves.
RationalPoint exact_at(const Environment& env, const std::vector<Vec2>& points, size_t i) {
  if (i == 0) return env.start;
  if (i + 1 == points.size()) return env.goal;
  return exact(points[i]);
}
bool rounds_to(Vec2 p, const RationalPoint& q) { return p.x == to_double(q.x) && p.y == to_double(q.y); }
}  // namespace

std::string check_jumps(const Environment& env, const Rational& l_max, const std::vector<Vec2>& jumps) {
  if (jumps.size() < 2) return "fewer than two landing points";
  if (!rounds_to(jumps.front(), env.start)) return "the first landing point is not the start";
  if (!rounds_to(jumps.back(), env.goal)) return "the last landing point is not the goal";
  const Rational l2 = l_max * l_max;
  for (size_t i = 0; i < jumps.size(); ++i) {
    auto p = exact_at(env, jumps, i);
    if (!point_free(env, p)) return "landing point " + std::to_string(i) + " is not strictly outside the obstacles";
    if (i > 0 && squared_distance(exact_at(env, jumps, i - 1), p) > l2)
      return "jump " + std::to_string(i) + " is longer than l_max";
  }
  return "";
}

std::string check_flea_plan(const Environment& env, const FleaPlan& plan) {
  if (!plan.found) return "";
  if (auto why = check_jumps(env, plan.l_max, plan.jumps); !why.empty()) return why;
  const Rational r2 = plan.l_max * plan.l_max / 4;
  const auto& path = plan.disk_path;
  if (path.size() < 2) return "the disk path has fewer than two points";
  size_t next_segment = 0;
  double next_t = 0;
  for (size_t k = 0; k < plan.cover.size(); ++k) {
    const auto& piece = plan.cover[k];
    if (piece.segment != next_segment || piece.t0 != next_t || piece.t1 <= piece.t0)
      return "cover piece " + std::to_string(k) + " does not continue the previous one";
    if (piece.segment + 1 >= path.size()) return "cover piece " + std::to_string(k) + " is off the path";
    auto a = exact_at(env, path, piece.segment), b = exact_at(env, path, piece.segment + 1);
    auto w = exact(piece.witness);
    if (!point_free(env, w)) return "the witness of cover piece " + std::to_string(k) + " is not free";
    for (double t : {piece.t0, piece.t1}) {
      Rational tq = rational_from_double(t);
      RationalPoint c{a.x + tq * (b.x - a.x), a.y + tq * (b.y - a.y)};
      if (squared_distance(c, w) > r2)
        return "the witness of cover piece " + std::to_string(k) + " is outside the disk";
    }
    if (piece.t1 == 1.0) {
      ++next_segment;
      next_t = 0;
    } else {
      next_t = piece.t1;
    }
  }
  if (next_segment != path.size() - 1) return "the cover does not reach the goal";
  if (!rounds_to(path.front(), env.start) || !rounds_to(path.back(), env.goal))
    return "the disk path does not join start and goal";
  return "";
}

std::size_t lattice_flea_optimum(const Environment& env, const Rational& l_max_q, int per_jump, std::vector<Vec2>* path) {
  const double l_max = to_double(l_max_q);
  const double spacing = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(l_max / per_jump))));
  const Rational l2 = l_max_q * l_max_q, g = rational_from_double(spacing);
  Vec2 lo = env.start_d(), hi = lo;
  auto grow = [&](Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  };
  grow(env.goal_d());
  for (const auto& poly : env.polygons) {
    grow(poly.lo);
    grow(poly.hi);
  }
  const long i0 = static_cast<long>(std::floor((lo.x - l_max) / spacing));
  const long j0 = static_cast<long>(std::floor((lo.y - l_max) / spacing));
  const long ni = static_cast<long>(std::ceil((hi.x + l_max) / spacing)) - i0 + 1;
  const long nj = static_cast<long>(std::ceil((hi.y + l_max) / spacing)) - j0 + 1;
  const long start = ni * nj;
  auto point = [&](long k) -> Vec2 {
    if (k == start) return env.start_d();
    return {(i0 + k % ni) * spacing, (j0 + k / ni) * spacing};
  };
  auto exact_point = [&](long k) -> RationalPoint {
    if (k == start) return env.start;
    return {Rational(i0 + k % ni) * g, Rational(j0 + k / ni) * g};
  };
  std::vector<char> free(static_cast<size_t>(ni * nj));
  for (long k = 0; k < ni * nj; ++k) free[k] = free_double(env, point(k));
  const long span = static_cast<long>(std::floor(l_max / spacing)) + 1;
  std::vector<std::pair<long, long>> offsets;
  for (long di = -span; di <= span; ++di)
    for (long dj = -span; dj <= span; ++dj)
      if ((di || dj) && Rational(di * di + dj * dj) * g * g <= l2) offsets.push_back({di, dj});
  std::vector<long> parent(static_cast<size_t>(ni * nj + 1), -2);
  std::vector<int> depth(static_cast<size_t>(ni * nj + 1), 0);
  std::deque<long> queue{start};
  parent[start] = -1;
  const Vec2 goal = env.goal_d();
  long last = -2;
  while (!queue.empty()) {
    long k = queue.front();
    queue.pop_front();
    if (distance(point(k), goal) <= l_max * (1 + 1e-9) && squared_distance(exact_point(k), env.goal) <= l2) {
      last = k;
      break;
    }
    auto visit = [&](long m) {
      if (m < 0 || m >= ni * nj || !free[m] || parent[m] != -2) return;
      parent[m] = k;
      depth[m] = depth[k] + 1;
      queue.push_back(m);
    };
    if (k == start) {
      for (long m = 0; m < ni * nj; ++m)
        if (distance(point(m), point(k)) <= l_max * (1 + 1e-9) && squared_distance(exact_point(m), env.start) <= l2)
          visit(m);
      continue;
    }
    long i = k % ni, j = k / ni;
    for (auto [di, dj] : offsets) {
      long a = i + di, b = j + dj;
      if (a < 0 || a >= ni || b < 0 || b >= nj) continue;
      visit(b * ni + a);
    }
  }
  if (last == -2) return 0;
  if (path) {
    path->clear();
    path->push_back(goal);
    for (long k = last; k != -1; k = parent[k]) path->push_back(point(k));
    std::reverse(path->begin(), path->end());
  }
  return static_cast<size_t>(depth[last] + 1);
}

}  // namespace footlab::geometry
