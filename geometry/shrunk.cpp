#include "geometry/shrunk.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace footlab::geometry {

namespace {

// A curve of points at distance ρ from one boundary feature: the inward offset line of an
// edge (restricted to the edge's normal band) or the circle about a vertex.
struct Primitive {
  bool circle = false;
  Vec2 a, b;        // line: the offset segment (edge translated inwards by ρ); circle: centre a
  Vec2 normal;      // line: inward unit normal
  int edge = -1;    // the edge index (line) or vertex index (circle)
};

Vec2 gradient(const Primitive& f, Vec2 p) {
  return f.circle ? normalized(p - f.a) : f.normal;
}

void intersect(const Primitive& f, const Primitive& g, double rho, std::vector<Vec2>& out) {
  if (!f.circle && !g.circle) {
    Vec2 u = f.b - f.a, v = g.b - g.a;
    double den = cross(u, v);
    if (std::abs(den) <= 1e-14 * norm(u) * norm(v)) return;
    double s = cross(g.a - f.a, v) / den, t = cross(g.a - f.a, u) / den;
    const double tol = 1e-12;
    if (s < -tol || s > 1 + tol || t < -tol || t > 1 + tol) return;
    out.push_back(f.a + s * u);
    return;
  }
  if (f.circle && g.circle) {
    Vec2 d = g.a - f.a;
    double dist = norm(d);
    if (dist <= 0 || dist > 2 * rho) return;
    double h = std::sqrt(std::max(0.0, rho * rho - dist * dist / 4));
    Vec2 mid = f.a + 0.5 * d, n = perp_left(normalized(d));
    out.push_back(mid + h * n);
    out.push_back(mid - h * n);
    return;
  }
  const Primitive& line = f.circle ? g : f;
  const Primitive& circ = f.circle ? f : g;
  Vec2 u = line.b - line.a;
  double len2 = dot(u, u);
  Vec2 w = line.a - circ.a;
  double B = dot(w, u), C = dot(w, w) - rho * rho;
  double disc = B * B - len2 * C;
  if (disc < 0) return;
  double sq = std::sqrt(disc);
  for (double s : {(-B - sq) / len2, (-B + sq) / len2})
    if (s >= -1e-12 && s <= 1 + 1e-12) out.push_back(line.a + s * u);
}

}  // namespace

double boundary_distance(const Polygon& polygon, Vec2 p) {
  const auto& v = polygon.vertices;
  double best = 1e300;
  for (size_t i = 0; i < v.size(); ++i) {
    Vec2 a = v[i], u = v[(i + 1) % v.size()] - a;
    double t = std::clamp(dot(p - a, u) / dot(u, u), 0.0, 1.0);
    best = std::min(best, distance(p, a + t * u));
  }
  return best;
}

bool inside_polygon(const Polygon& polygon, Vec2 p) {
  const auto& v = polygon.vertices;
  bool inside = false;
  for (size_t i = 0, j = v.size() - 1; i < v.size(); j = i++) {
    if ((v[i].y > p.y) != (v[j].y > p.y)) {
      double x = v[j].x + (p.y - v[j].y) * (v[i].x - v[j].x) / (v[i].y - v[j].y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

ShrunkObstacle shrink(const Polygon& polygon, double rho) {
  ShrunkObstacle result;
  result.polygon = &polygon;
  result.radius = rho;
  const auto& v = polygon.vertices;
  const size_t n = v.size();
  std::vector<Primitive> primitives;
  for (size_t i = 0; i < n; ++i) {
    Vec2 a = v[i], b = v[(i + 1) % n];
    Vec2 normal = normalized(perp_left(b - a));  // counter-clockwise: the interior is on the left
    primitives.push_back({false, a + rho * normal, b + rho * normal, normal, static_cast<int>(i)});
  }
  for (size_t i = 0; i < n; ++i) {
    // Only reflex vertices carry an arc of P'; circles about convex vertices are kept out by
    // the distance filter anyway, so skip them to save work.
    Vec2 prev = v[(i + n - 1) % n], next = v[(i + 1) % n];
    if (cross(v[i] - prev, next - v[i]) < 0)
      primitives.push_back({true, v[i], v[i], {0, 0}, static_cast<int>(i)});
  }
  double scale = 1 + std::max({std::abs(polygon.lo.x), std::abs(polygon.lo.y), std::abs(polygon.hi.x),
                               std::abs(polygon.hi.y), rho});
  const double tol = 1e-10 * scale;
  std::vector<Vec2> candidates;
  for (size_t i = 0; i < primitives.size(); ++i)
    for (size_t j = i + 1; j < primitives.size(); ++j) {
      const auto &f = primitives[i], &g = primitives[j];
      // An edge line and the circle of one of its own endpoints are tangent there.
      if (f.circle != g.circle) {
        const auto& line = f.circle ? g : f;
        const auto& circ = f.circle ? f : g;
        size_t e = static_cast<size_t>(line.edge), c = static_cast<size_t>(circ.edge);
        if (c == e || c == (e + 1) % n) continue;
      }
      candidates.clear();
      intersect(f, g, rho, candidates);
      for (Vec2 p : candidates) {
        if (p.x < polygon.lo.x || p.x > polygon.hi.x || p.y < polygon.lo.y || p.y > polygon.hi.y) continue;
        if (!inside_polygon(polygon, p)) continue;
        if (boundary_distance(polygon, p) < rho - tol) continue;
        Vec2 ga = gradient(f, p), gb = gradient(g, p);
        if (std::abs(cross(ga, gb)) < 1e-9) continue;  // tangent contact: no corner
        Vec2 ta = perp_left(ga), tb = perp_left(gb);
        if (dot(ta, gb) < 0) ta = -1.0 * ta;
        if (dot(tb, ga) < 0) tb = -1.0 * tb;
        bool duplicate = false;
        for (const auto& c : result.corners)
          if (distance(c.point, p) <= 10 * tol) duplicate = true;
        if (!duplicate) result.corners.push_back({p, ta, tb});
      }
    }
  result.lo = {1e300, 1e300};
  result.hi = {-1e300, -1e300};
  for (const auto& c : result.corners) {
    result.lo = {std::min(result.lo.x, c.point.x), std::min(result.lo.y, c.point.y)};
    result.hi = {std::max(result.hi.x, c.point.x), std::max(result.hi.y, c.point.y)};
  }
  return result;
}

namespace {

struct Interval {
  double lo, hi;
};

// The parameters t in [0, 1] with |a + t d - centre| <= r.
std::optional<Interval> disk_interval(Vec2 a, Vec2 d, Vec2 centre, double r) {
  Vec2 w = a - centre;
  double A = dot(d, d), B = dot(w, d), C = dot(w, w) - r * r;
  double disc = B * B - A * C;
  if (disc < 0) return std::nullopt;
  double sq = std::sqrt(disc);
  return Interval{(-B - sq) / A, (-B + sq) / A};
}

// Parameters t with 0 <= lin0 + t lin1 <= span (a slab).
std::optional<Interval> slab_interval(double lin0, double lin1, double lo, double hi) {
  if (std::abs(lin1) < 1e-300) {
    if (lin0 < lo || lin0 > hi) return std::nullopt;
    return Interval{-1e300, 1e300};
  }
  double t0 = (lo - lin0) / lin1, t1 = (hi - lin0) / lin1;
  return Interval{std::min(t0, t1), std::max(t0, t1)};
}

std::optional<Interval> meet(std::optional<Interval> x, std::optional<Interval> y) {
  if (!x || !y) return std::nullopt;
  Interval r{std::max(x->lo, y->lo), std::min(x->hi, y->hi)};
  if (r.lo > r.hi) return std::nullopt;
  return r;
}

}  // namespace

bool segment_clear(const ShrunkObstacle& obstacle, Vec2 a, Vec2 b) {
  if (obstacle.corners.empty()) return true;
  if (std::max(a.x, b.x) < obstacle.lo.x || std::min(a.x, b.x) > obstacle.hi.x ||
      std::max(a.y, b.y) < obstacle.lo.y || std::min(a.y, b.y) > obstacle.hi.y)
    return true;
  const auto& v = obstacle.polygon->vertices;
  const size_t n = v.size();
  const Vec2 d = b - a;
  const double len = norm(d);
  if (len == 0) return boundary_distance(*obstacle.polygon, a) <= obstacle.radius * (1 + 1e-9) ||
                       !inside_polygon(*obstacle.polygon, a);
  // The part of the segment inside the polygon: split at the boundary crossings.
  std::vector<double> cuts{0.0, 1.0};
  for (size_t i = 0; i < n; ++i) {
    Vec2 p = v[i], u = v[(i + 1) % n] - p;
    double den = cross(d, u);
    if (den == 0) continue;
    double t = cross(p - a, u) / den, s = cross(p - a, d) / den;
    if (t > 0 && t < 1 && s >= 0 && s <= 1) cuts.push_back(t);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<Interval> inside;
  for (size_t k = 0; k + 1 < cuts.size(); ++k) {
    if (cuts[k + 1] - cuts[k] <= 0) continue;
    if (inside_polygon(*obstacle.polygon, a + (0.5 * (cuts[k] + cuts[k + 1])) * d))
      inside.push_back({cuts[k], cuts[k + 1]});
  }
  if (inside.empty()) return true;
  // The ρ-neighbourhood of each edge (a stadium) meets the line in one interval.
  const double r = obstacle.radius * (1 + 1e-9);
  std::vector<Interval> covered;
  for (size_t i = 0; i < n; ++i) {
    Vec2 p = v[i], q = v[(i + 1) % n], u = q - p;
    double ul = norm(u);
    Vec2 e = (1.0 / ul) * u, nrm = perp_left(e);
    auto band = meet(slab_interval(dot(a - p, e), dot(d, e), 0, ul),
                     slab_interval(dot(a - p, nrm), dot(d, nrm), -r, r));
    std::optional<Interval> hull;
    for (auto piece : {band, disk_interval(a, d, p, r), disk_interval(a, d, q, r)}) {
      if (!piece) continue;
      hull = hull ? Interval{std::min(hull->lo, piece->lo), std::max(hull->hi, piece->hi)} : *piece;
    }
    if (hull) covered.push_back(*hull);
  }
  std::sort(covered.begin(), covered.end(), [](Interval x, Interval y) { return x.lo < y.lo; });
  const double slack = 1e-12;
  for (const auto& part : inside) {
    double reach = part.lo;
    for (const auto& c : covered) {
      if (c.lo > reach + slack) break;
      reach = std::max(reach, c.hi);
      if (reach >= part.hi - slack) break;
    }
    if (reach < part.hi - slack) return false;
  }
  return true;
}

bool tangent_at(const ShrunkCorner& corner, Vec2 u) {
  double ca = cross(u, corner.tangent_a), cb = cross(u, corner.tangent_b);
  return ca * cb >= -1e-12;
}

}  // namespace footlab::geometry
