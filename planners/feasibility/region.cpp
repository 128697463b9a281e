#include "planners/feasibility/region.hpp"

#include <algorithm>
#include <cmath>

#include "planners/feasibility/parameter_space.hpp"
#include "support/error.hpp"

namespace footlab::planners::feasibility {

Region region_from_vertices(std::vector<Eigen::Vector2d> v) {
  Region r;
  r.vertices = std::move(v);
  const std::size_t n = r.vertices.size();
  ensure(n >= 3, "region: fewer than 3 vertices");
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = r.vertices[(i + 1) % n] - r.vertices[i];
    const Eigen::Vector2d normal = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for ccw
    r.normals.push_back(normal);
    r.offsets.push_back(normal.dot(r.vertices[i]));
  }
  return r;
}

bool Region::contains(const Eigen::Vector2d& p) const {
  for (std::size_t i = 0; i < normals.size(); ++i)
    if (normals[i].dot(p) > offsets[i]) return false;
  return true;
}

double Region::area() const {
  double a = 0;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    const Eigen::Vector2d& p = vertices[i];
    const Eigen::Vector2d& q = vertices[(i + 1) % vertices.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a / 2;
}

Eigen::Vector2d Region::uniform_point(support::Rng& rng) const {
  Eigen::Vector2d lo = vertices[0], hi = vertices[0];
  for (const auto& v : vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
  for (;;) {
    const Eigen::Vector2d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()));
    if (contains(p)) return p;
  }
}

support::Json Region::to_json() const {
  support::Json A = support::Json::array(), vs = support::Json::array();
  for (const auto& n : normals) A.push_back({n.x(), n.y()});
  for (const auto& v : vertices) vs.push_back({v.x(), v.y()});
  return {{"A", A}, {"b", offsets}, {"vertices", vs}, {"area_m2", area()},
          {"frame", "swing foot (x, y) relative to the stable foot, left swing foot; mirror y for the right"}};
}

Region read_region(const std::string& path) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, path);
  const support::JsonField vs = root["vertices"];
  const std::size_t n = vs.expect_array(3);
  std::vector<Eigen::Vector2d> v;
  for (std::size_t i = 0; i < n; ++i) {
    if (vs[i].expect_array(2) != 2) vs[i].fail("expected [x, y]");
    v.push_back({vs[i][0].as_double(), vs[i][1].as_double()});
  }
  Region r = region_from_vertices(v);
  // A repeated vertex gives an edge without a direction, coordinates near the largest double one
  // whose normal overflows: either way a row of A·x <= b would be 0 or NaN.
  for (std::size_t i = 0; i < n; ++i)
    if (!(r.normals[i].squaredNorm() > 0.5) || !std::isfinite(r.offsets[i]))
      vs[i].fail("the edge to the next vertex has no direction (a repeated vertex) or does not fit in a double");
  if (!(r.area() > 0)) vs.fail("the vertices must be counter-clockwise and enclose a positive area");
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      if (j != i && j != (i + 1) % n && r.normals[i].dot(v[j]) > r.offsets[i] + 1e-12) vs.fail("the polygon is not convex");
  return r;
}

namespace {

struct Trapezoid {
  double y0, y1, w0, w1;  // half-widths w0 at y0, w1 at y1
  double area() const { return (y1 - y0) * (w0 + w1); }
  std::vector<Eigen::Vector2d> lattice(double grow, int n) const {
    const double a = std::max(kYMin, y0 - grow), b = std::min(kYMax, y1 + grow);
    std::vector<Eigen::Vector2d> out;
    for (int j = 0; j < n; ++j) {
      const double v = static_cast<double>(j) / (n - 1), y = a + v * (b - a);
      const double t = (y - y0) / (y1 - y0);
      const double w = std::min(kXMax, w0 + t * (w1 - w0) + grow);
      for (int i = 0; i < n; ++i) out.push_back({(2.0 * i / (n - 1) - 1) * w, y});
    }
    return out;
  }
  bool contains_grown(const Eigen::Vector2d& p, double grow) const {
    if (p.y() < y0 - grow || p.y() > y1 + grow) return false;
    const double t = (p.y() - y0) / (y1 - y0);
    return std::abs(p.x()) <= w0 + t * (w1 - w0) + grow;
  }
};

}  // namespace

RegionResult find_region(const approx::CompiledApproximation& f, const RegionSearch& s) {
  ensure(f.dimension() == 4, "find_region: expects the 4-parameter approximation");
  std::vector<Trapezoid> candidates;
  const int ny = static_cast<int>(std::lround((kYMax - kYMin) / s.grid)), nx = static_cast<int>(std::lround(kXMax / s.grid));
  for (int a = 0; a <= ny; ++a)
    for (int b = a + 1; b <= ny; ++b)
      for (int i = 0; i <= nx; ++i)
        for (int j = 0; j <= nx; ++j)
          if (i + j > 0) candidates.push_back({kYMin + a * s.grid, kYMin + b * s.grid, i * s.grid, j * s.grid});
  // Largest first; ties by the tuple, so that the choice is deterministic.
  std::sort(candidates.begin(), candidates.end(), [](const Trapezoid& p, const Trapezoid& q) {
    if (p.area() != q.area()) return p.area() > q.area();
    return std::tie(p.y0, p.y1, p.w0, p.w1) < std::tie(q.y0, q.y1, q.w0, q.w1);
  });
  const auto& pts = f.data().sample_points;
  const auto& vals = f.data().sample_values;
  RegionResult r;
  for (const Trapezoid& c : candidates) {
    ++r.candidates_tested;
    const std::vector<Eigen::Vector2d> L = c.lattice(s.margin, s.lattice);
    bool ok = true;
    for (std::size_t i = 0; ok && i < L.size(); ++i)
      for (std::size_t j = 0; ok && j < L.size(); ++j) {
        const double x[4] = {L[i].x(), L[i].y(), L[j].x(), L[j].y()};
        ok = f.evaluate(x) > 0;
      }
    for (std::size_t k = 0; ok && k < vals.size(); ++k)
      if (vals[k] <= 0 && c.contains_grown({pts[4 * k], pts[4 * k + 1]}, s.margin) &&
          c.contains_grown({pts[4 * k + 2], pts[4 * k + 3]}, s.margin))
        ok = false;
    if (!ok) continue;
    r.found = true;
    std::vector<Eigen::Vector2d> v = {{-c.w0, c.y0}};
    if (c.w0 > 0) v.push_back({c.w0, c.y0});
    v.push_back({c.w1, c.y1});
    if (c.w1 > 0) v.push_back({-c.w1, c.y1});
    r.region = region_from_vertices(v);
    return r;
  }
  return r;
}

}  // namespace footlab::planners::feasibility
