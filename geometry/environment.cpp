#include "geometry/environment.hpp"

#include <algorithm>

#include "geometry/exact_kernel.hpp"
#include "geometry/exact_predicates.hpp"
#include "support/error.hpp"

namespace footlab::geometry {

namespace {
Rational signed_area2(const std::vector<RationalPoint>& v) {
  Rational a = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return a;
}

RationalPoint point_from_json(const support::JsonField& f) {
  f.expect_array(2);
  if (f.size() != 2) f.fail("a point is [x, y]");
  return {rational_from_json(f[0]), rational_from_json(f[1])};
}
}  // namespace

Polygon make_polygon(std::vector<RationalPoint> vertices) {
  Polygon poly;
  if (vertices.size() >= 3 && signed_area2(vertices) < 0) std::reverse(vertices.begin(), vertices.end());
  poly.exact = std::move(vertices);
  poly.lo = {1e300, 1e300};
  poly.hi = {-1e300, -1e300};
  for (const auto& p : poly.exact) {
    Vec2 d{to_double(p.x), to_double(p.y)};
    poly.vertices.push_back(d);
    poly.lo = {std::min(poly.lo.x, d.x), std::min(poly.lo.y, d.y)};
    poly.hi = {std::max(poly.hi.x, d.x), std::max(poly.hi.y, d.y)};
  }
  return poly;
}

void validate_environment(const Environment& env, const std::string& where) {
  for (size_t i = 0; i < env.polygons.size(); ++i)
    if (auto why = why_not_simple(env.polygons[i].exact))
      throw InputError(where + ": polygons[" + std::to_string(i) + "]", *why);
  for (size_t i = 0; i < env.polygons.size(); ++i)
    for (size_t j = i + 1; j < env.polygons.size(); ++j) {
      const auto &a = env.polygons[i], &b = env.polygons[j];
      if (a.hi.x < b.lo.x || b.hi.x < a.lo.x || a.hi.y < b.lo.y || b.hi.y < a.lo.y) continue;
      if (polygons_meet(a.exact, b.exact))
        throw InputError(where + ": polygons[" + std::to_string(j) + "]",
                         "touches or overlaps polygons[" + std::to_string(i) +
                             "] (obstacles must be pairwise disjoint)");
    }
  for (auto [name, p] : {std::pair{"start", &env.start}, std::pair{"goal", &env.goal}})
    for (size_t i = 0; i < env.polygons.size(); ++i)
      if (locate(*p, env.polygons[i].exact) != Side::outside)
        throw InputError(where + ": " + name,
                         "lies inside or on polygons[" + std::to_string(i) + "] (it must be free)");
}

Environment environment_from_json(const support::Json& json, const std::string& where) {
  support::JsonField root(json, where);
  root.expect_object();
  root.expect_keys({"start", "goal", "polygons"});
  Environment env;
  env.start = point_from_json(root["start"]);
  env.goal = point_from_json(root["goal"]);
  auto polys = root["polygons"];
  size_t n = polys.expect_array();
  for (size_t i = 0; i < n; ++i) {
    auto pf = polys[i];
    size_t m = pf.expect_array();
    if (m < 3) pf.fail("a polygon needs at least 3 vertices");
    std::vector<RationalPoint> vertices;
    for (size_t k = 0; k < m; ++k) vertices.push_back(point_from_json(pf[k]));
    env.polygons.push_back(make_polygon(std::move(vertices)));
  }
  validate_environment(env, where);
  return env;
}

Environment read_environment(const std::filesystem::path& path) {
  return environment_from_json(support::read_json_file(path), path.string());
}

support::Json point_json(Vec2 p) { return support::Json::array({p.x, p.y}); }
support::Json point_json(const RationalPoint& p) {
  return support::Json::array({to_string(p.x), to_string(p.y)});
}

support::Json environment_to_json(const Environment& env) {
  support::Json polys = support::Json::array();
  for (const auto& poly : env.polygons) {
    support::Json vs = support::Json::array();
    for (const auto& p : poly.exact) vs.push_back(point_json(p));
    polys.push_back(vs);
  }
  return {{"start", point_json(env.start)}, {"goal", point_json(env.goal)}, {"polygons", polys}};
}

}  // namespace footlab::geometry
