// Shrunk obstacles (§6.1, Fig. 6.2 top): CGAL's inset and our corners against hand-computed results.
#include <cmath>

#include <gtest/gtest.h>

#include "geometry/environment.hpp"
#include "geometry/exact_predicates.hpp"
#include "geometry/offset.hpp"
#include "geometry/shrunk.hpp"

using namespace footlab::geometry;

namespace {
Polygon poly(std::vector<std::pair<double, double>> pts) {
  std::vector<RationalPoint> v;
  for (auto [x, y] : pts) v.push_back({rational_from_double(x), rational_from_double(y)});
  return make_polygon(v);
}
double total_area(const std::vector<InsetComponent>& cs) {
  double a = 0;
  for (const auto& c : cs) a += inset_area(c);
  return a;
}
bool has_corner(const ShrunkObstacle& s, double x, double y) {
  for (const auto& c : s.corners)
    if (std::abs(c.point.x - x) < 1e-9 && std::abs(c.point.y - y) < 1e-9) return true;
  return false;
}
}  // namespace

TEST(Inset, SquareShrinksToSquare) {
  Polygon p = poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  auto inset = cgal_inset(p.exact, Rational(1));
  ASSERT_EQ(inset.size(), 1u);
  EXPECT_NEAR(total_area(inset), 4.0, 1e-4);
  auto s = shrink(p, 1.0);
  EXPECT_EQ(s.corners.size(), 4u);
  EXPECT_TRUE(has_corner(s, 1, 1));
  EXPECT_TRUE(has_corner(s, 3, 3));
}

TEST(Inset, CollinearVerticesAddNoCorner) {
  Polygon p = poly({{0, 0}, {2, 0}, {4, 0}, {4, 2}, {4, 4}, {0, 4}});
  EXPECT_EQ(shrink(p, 1.0).corners.size(), 4u);
  EXPECT_NEAR(total_area(cgal_inset(p.exact, Rational(1))), 4.0, 1e-4);
}

TEST(Inset, LShapeHasAnArcAboutTheReflexVertex) {
  // Hand computation: 3 + 3 - 1 (the two arms) + the square (1.5, 2)² minus a quarter disk of
  // radius 1/2 about the reflex vertex (2, 2): 5.25 - π/16.
  Polygon p = poly({{0, 0}, {4, 0}, {4, 2}, {2, 2}, {2, 4}, {0, 4}});
  auto inset = cgal_inset(p.exact, Rational(1, 2));
  ASSERT_EQ(inset.size(), 1u);
  EXPECT_NEAR(total_area(inset), 5.25 - M_PI / 16, 1e-4);
  int arcs = 0;
  for (const auto& c : inset[0])
    if (c.circular) {
      ++arcs;
      EXPECT_NEAR(c.centre.x, 2, 1e-9);
      EXPECT_NEAR(c.centre.y, 2, 1e-9);
      EXPECT_NEAR(c.radius, 0.5, 1e-9);
    }
  EXPECT_EQ(arcs, 1);
  auto s = shrink(p, 0.5);
  EXPECT_EQ(s.corners.size(), 5u);  // the five convex vertices; arc junctions are tangent
  EXPECT_TRUE(has_corner(s, 3.5, 1.5));
  EXPECT_TRUE(has_corner(s, 1.5, 3.5));
}

TEST(Inset, ThinPolygonVanishes) {
  Polygon p = poly({{0, 0}, {10, 0}, {10, 0.8}, {0, 0.8}});
  EXPECT_TRUE(cgal_inset(p.exact, Rational(1, 2)).empty());
  EXPECT_TRUE(shrink(p, 0.5).corners.empty());
  // Half the width exactly: a degenerate segment, no interior.
  EXPECT_TRUE(shrink(p, 0.4 + 1e-6).corners.empty());
}

TEST(Inset, DumbbellSplitsIntoTwoComponents) {
  Polygon p = poly({{0, 0}, {3, 0}, {3, 1.2}, {5, 1.2}, {5, 0}, {8, 0}, {8, 3}, {5, 3}, {5, 1.8}, {3, 1.8}, {3, 3}, {0, 3}});
  auto inset = cgal_inset(p.exact, Rational(1, 2));
  EXPECT_EQ(inset.size(), 2u);
  // The trimmed corners where the inset pinches off: at distance exactly ρ from the boundary.
  auto s = shrink(p, 0.5);
  // Four per square, and one where the arcs about the two reflex vertices of each mouth meet
  // (the inset pinches there: a sharp corner, e.g. (2.6, 1.5)).
  EXPECT_EQ(s.corners.size(), 10u);
  bool pinch = false;
  for (const auto& c : s.corners) pinch = pinch || (std::abs(c.point.x - 2.6) < 1e-9 && std::abs(c.point.y - 1.5) < 1e-9);
  EXPECT_TRUE(pinch);
  for (const auto& c : s.corners) EXPECT_NEAR(boundary_distance(p, c.point), 0.5, 1e-9);
}

TEST(Inset, StarCornersLieOnCgalInsetBoundary) {
  std::vector<std::pair<double, double>> pts;
  for (int i = 0; i < 10; ++i) {
    double a = 2 * M_PI * i / 10, rad = i % 2 ? 1.0 : 3.0;
    pts.push_back({std::round(1000 * rad * std::cos(a)) / 1000, std::round(1000 * rad * std::sin(a)) / 1000});
  }
  Polygon p = poly(pts);
  auto s = shrink(p, 0.3);
  auto inset = cgal_inset(p.exact, Rational(3, 10));
  ASSERT_FALSE(inset.empty());
  EXPECT_EQ(s.corners.size(), 5u);  // one per spike
  for (const auto& c : s.corners) {
    double best = 1e9;
    for (const auto& comp : inset)
      for (const auto& curve : comp) best = std::min(best, distance(curve.source, c.point));
    EXPECT_LT(best, 1e-4);  // each sharp corner is a vertex of CGAL's inset
  }
}

TEST(Collision, StrongAndWeakCollisionOfADiskAreExact) {
  Environment env;
  env.polygons.push_back(poly({{0, 0}, {4, 0}, {4, 4}, {0, 4}}));
  const Rational r2(1);  // radius 1
  EXPECT_TRUE(disk_in_strong_collision(env, {Rational(2), Rational(2)}, r2));
  // Touching the boundary from inside: still covered (obstacles are closed).
  EXPECT_TRUE(disk_in_strong_collision(env, {Rational(1), Rational(2)}, r2));
  // The smallest step out: weakly collision-free.
  EXPECT_FALSE(disk_in_strong_collision(env, {Rational(1) - Rational(1, 1000000000), Rational(2)}, r2));
  EXPECT_FALSE(disk_in_strong_collision(env, {Rational(-1, 2), Rational(2)}, r2));
  // Foot disks: touching the boundary from outside is a collision.
  EXPECT_FALSE(disk_free(env, {Rational(5), Rational(2)}, r2));
  EXPECT_TRUE(disk_free(env, {Rational(5) + Rational(1, 1000000000), Rational(2)}, r2));
}
