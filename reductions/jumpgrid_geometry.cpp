#include "reductions/jumpgrid_geometry.hpp"

#include <algorithm>
#include <numeric>

namespace footlab::reductions {

namespace {
using i128 = __int128;

struct Box {
  std::int64_t xlo, ylo, xhi, yhi;
};

Box bounding_box(const LatticePolygon& p) {
  Box b{p[0].x, p[0].y, p[0].x, p[0].y};
  for (const auto& v : p) {
    b.xlo = std::min(b.xlo, v.x), b.xhi = std::max(b.xhi, v.x);
    b.ylo = std::min(b.ylo, v.y), b.yhi = std::max(b.yhi, v.y);
  }
  return b;
}

bool boxes_meet(const Box& a, const Box& b) {
  return a.xlo <= b.xhi && b.xlo <= a.xhi && a.ylo <= b.yhi && b.ylo <= a.yhi;
}
}  // namespace

namespace {
using u128 = unsigned __int128;

// p * q for |p|, |q| < 2^64 as a sign and an exact magnitude (< 2^128).
struct SignedProduct {
  int sign;
  u128 magnitude;
};
SignedProduct product(i128 p, i128 q) {
  const int sign = ((p > 0) - (p < 0)) * ((q > 0) - (q < 0));
  const u128 mp = u128(p < 0 ? -p : p), mq = u128(q < 0 ? -q : q);
  return {sign, mp * mq};
}

// Sign of l - r.
int compare(const SignedProduct& l, const SignedProduct& r) {
  if (l.sign != r.sign) return l.sign > r.sign ? 1 : -1;
  if (l.magnitude == r.magnitude) return 0;
  const int larger = l.magnitude > r.magnitude ? 1 : -1;
  return l.sign >= 0 ? larger : -larger;
}
}  // namespace

int orientation(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c) {
  // (b - a) x (c - a); each difference of two coordinates has |d| < 2^64.
  return compare(product(i128(b.x) - a.x, i128(c.y) - a.y), product(i128(b.y) - a.y, i128(c.x) - a.x));
}

bool on_segment(const LatticePoint& p, const LatticePoint& a, const LatticePoint& b) {
  return orientation(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

bool segments_intersect(const LatticePoint& a, const LatticePoint& b, const LatticePoint& c, const LatticePoint& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 * o2 < 0 && o3 * o4 < 0) return true;
  return on_segment(c, a, b) || on_segment(d, a, b) || on_segment(a, c, d) || on_segment(b, c, d);
}

bool in_closed_polygon(const LatticePoint& p, const LatticePolygon& polygon) {
  const std::size_t n = polygon.size();
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const LatticePoint& a = polygon[i];
    const LatticePoint& b = polygon[(i + 1) % n];
    if (on_segment(p, a, b)) return true;
    // Crossing number with the half-open rule on y: the edge counts if it straddles p.y and
    // crosses the horizontal ray to the right of p.
    if ((a.y > p.y) != (b.y > p.y)) {
      const int o = orientation(a, b, p);
      if ((b.y > a.y) ? o > 0 : o < 0) inside = !inside;
    }
  }
  return inside;
}

bool is_simple_polygon(const LatticePolygon& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (polygon[i] == polygon[(i + 1) % n]) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const LatticePoint &a = polygon[i], &b = polygon[(i + 1) % n];
    for (std::size_t j = i + 1; j < n; ++j) {
      const LatticePoint &c = polygon[j], &d = polygon[(j + 1) % n];
      const bool next = j == i + 1, prev = (j + 1) % n == i;
      if (next || prev) {
        // Consecutive edges share one vertex; they must not overlap along a line.
        const LatticePoint& shared = next ? b : a;
        const LatticePoint& far_of_first = next ? a : b;
        const LatticePoint& far_of_second = next ? d : c;
        if (orientation(far_of_first, shared, far_of_second) == 0 &&
            (on_segment(far_of_second, far_of_first, shared) || on_segment(far_of_first, shared, far_of_second)))
          return false;
        continue;
      }
      if (segments_intersect(a, b, c, d)) return false;
    }
  }
  // A closed curve of collinear vertices would overlap itself and fail above; require a turn,
  // so the polygon has area.
  for (std::size_t i = 0; i < n; ++i)
    if (orientation(polygon[i], polygon[(i + 1) % n], polygon[(i + 2) % n]) != 0) return true;
  return false;
}

bool closed_polygons_disjoint(const LatticePolygon& a, const LatticePolygon& b) {
  if (!boxes_meet(bounding_box(a), bounding_box(b))) return true;
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (segments_intersect(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return false;
  // Boundaries do not meet: the regions meet only if one contains the other.
  return !in_closed_polygon(a[0], b) && !in_closed_polygon(b[0], a);
}

std::vector<std::pair<std::size_t, std::size_t>> intersecting_polygon_pairs(const std::vector<LatticePolygon>& polygons,
                                                                            std::size_t max_pairs) {
  std::vector<Box> boxes;
  boxes.reserve(polygons.size());
  for (const auto& p : polygons) boxes.push_back(bounding_box(p));
  std::vector<std::size_t> order(polygons.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return boxes[i].xlo < boxes[j].xlo; });
  std::vector<std::pair<std::size_t, std::size_t>> found;
  for (std::size_t a = 0; a < order.size(); ++a) {
    for (std::size_t b = a + 1; b < order.size() && boxes[order[b]].xlo <= boxes[order[a]].xhi; ++b) {
      const std::size_t i = order[a], j = order[b];
      if (!boxes_meet(boxes[i], boxes[j])) continue;
      if (!closed_polygons_disjoint(polygons[i], polygons[j])) {
        found.emplace_back(std::min(i, j), std::max(i, j));
        if (found.size() >= max_pairs) return found;
      }
    }
  }
  return found;
}

}  // namespace footlab::reductions
