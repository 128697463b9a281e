// Exact predicates, rasterisation and validation of jump instances (§2.4).
#include <gtest/gtest.h>

#include "reductions/jumpgrid_instance.hpp"
#include "reductions/jumpgrid_raster.hpp"
#include "support/bigint.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

LatticePolygon square(std::int64_t x, std::int64_t y, std::int64_t side) {
  return {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
}

support::Json instance_json(const std::vector<LatticePolygon>& polygons, LatticePoint s = {-10, -10},
                            LatticePoint g = {20, 20}) {
  JumpInstance i;
  i.start = s, i.goal = g, i.polygons = polygons;
  return jump_instance_to_json(i);
}

TEST(JumpGeometry, BoundaryCountsAsCollision) {
  const LatticePolygon tri{{0, 0}, {6, 0}, {0, 6}};
  EXPECT_TRUE(in_closed_polygon({0, 0}, tri));   // vertex
  EXPECT_TRUE(in_closed_polygon({3, 0}, tri));   // on an axis edge
  EXPECT_TRUE(in_closed_polygon({3, 3}, tri));   // on the slanted edge
  EXPECT_TRUE(in_closed_polygon({1, 1}, tri));   // inside
  EXPECT_FALSE(in_closed_polygon({4, 3}, tri));  // just outside the slanted edge
  EXPECT_FALSE(in_closed_polygon({-1, 0}, tri));
  // The rasteriser agrees: the point on the slanted edge is blocked, its neighbour is free.
  JumpInstance i;
  i.start = {-2, -2}, i.goal = {8, 8}, i.polygons = {tri};
  const JumpGrid grid = rasterise(i);
  EXPECT_FALSE(grid.is_free({3, 3}));
  EXPECT_FALSE(grid.is_free({6, 0}));
  EXPECT_TRUE(grid.is_free({4, 3}));
  EXPECT_TRUE(grid.is_free({7, 0}));
}

TEST(JumpGeometry, SimplePolygons) {
  EXPECT_TRUE(is_simple_polygon(square(0, 0, 3)));
  EXPECT_FALSE(is_simple_polygon({{0, 0}, {2, 2}, {2, 0}, {0, 2}}));  // bow tie
  EXPECT_FALSE(is_simple_polygon({{0, 0}, {1, 1}, {2, 2}}));          // zero area
  EXPECT_FALSE(is_simple_polygon({{0, 0}, {4, 0}, {2, 0}, {2, 3}}));  // an edge folds back
  EXPECT_FALSE(is_simple_polygon({{0, 0}, {4, 0}, {4, 4}, {2, 0}, {0, 4}}));  // vertex touches an edge
}

TEST(JumpGeometry, TouchingOrOverlappingPolygonsRejected) {
  // Sharing a corner, sharing part of an edge, crossing, and containment are all rejected.
  const std::vector<std::vector<LatticePolygon>> bad = {
      {square(0, 0, 2), square(2, 2, 2)},
      {square(0, 0, 2), square(2, 1, 2)},
      {square(0, 0, 4), square(2, 2, 4)},
      {square(0, 0, 8), square(2, 2, 2)},
      {{{0, 0}, {6, 0}, {0, 6}}, {{3, 3}, {8, 3}, {8, 8}}},  // vertex on a slanted edge
  };
  for (const auto& polygons : bad) {
    EXPECT_THROW(parse_jump_instance(instance_json(polygons), "t.json"), InputError);
  }
  // One lattice unit apart: accepted.
  EXPECT_NO_THROW(parse_jump_instance(instance_json({square(0, 0, 2), square(3, 0, 2)}), "t.json"));
}

TEST(JumpGeometry, StartOrGoalBlockedRejected) {
  EXPECT_THROW(parse_jump_instance(instance_json({square(0, 0, 2)}, {0, 1}), "t.json"), InputError);
  EXPECT_THROW(parse_jump_instance(instance_json({square(0, 0, 2)}, {-5, -5}, {2, 2}), "t.json"), InputError);
}

TEST(JumpGeometry, CoordinatesOutsideTheExactRangeRejected) {
  support::Json doc = instance_json({square(0, 0, 2)});
  doc["goal"] = support::Json::array({INT64_MAX, 0});
  EXPECT_THROW(parse_jump_instance(doc, "t.json"), InputError);
  doc["goal"] = support::Json::array({0, -INT64_MAX});
  EXPECT_THROW(parse_jump_instance(doc, "t.json"), InputError);
  doc["goal"] = support::Json::parse("[1e30, 0]");
  EXPECT_THROW(parse_jump_instance(doc, "t.json"), InputError);
  doc["goal"] = support::Json::parse("[18446744073709551615, 0]");
  EXPECT_THROW(parse_jump_instance(doc, "t.json"), InputError);
  doc["goal"] = support::Json::array({INT64_MAX - 1, -(INT64_MAX - 1)});
  EXPECT_NO_THROW(parse_jump_instance(doc, "t.json"));
}

// Orientation at the ends of the 64-bit range, where (b - a) x (c - a) needs 129 bits, against
// GMP.
TEST(JumpGeometry, OrientationIsExactOverTheWholeRange) {
  support::Rng rng(17);
  const std::int64_t edge = INT64_MAX - 1;
  auto coordinate = [&] {
    const std::uint64_t pick = rng.between(0, 3);
    const std::int64_t near = std::int64_t(rng.between(0, 5));
    return pick == 0 ? edge - near : pick == 1 ? -edge + near : std::int64_t(rng.next());
  };
  for (int trial = 0; trial < 20000; ++trial) {
    LatticePoint a{coordinate(), coordinate()}, b{coordinate(), coordinate()}, c{coordinate(), coordinate()};
    if (trial % 3 == 0) c = {b.x, b.y - 1};  // nearly collinear with huge legs
    using support::BigInt;
    const BigInt det = (BigInt(b.x) - a.x) * (BigInt(c.y) - a.y) - (BigInt(b.y) - a.y) * (BigInt(c.x) - a.x);
    ASSERT_EQ(orientation(a, b, c), sgn(det)) << trial;
  }
  const LatticePoint lo{-edge, -edge}, hi{edge, edge};
  EXPECT_EQ(orientation(lo, hi, {edge, edge - 1}), -1);
  EXPECT_EQ(orientation(lo, hi, {edge - 1, edge}), 1);
  EXPECT_EQ(orientation(lo, hi, {0, 0}), 0);
}

TEST(JumpGeometry, UnknownFieldRejected) {
  support::Json doc = instance_json({});
  doc["obstacles"] = support::Json::array();
  EXPECT_THROW(parse_jump_instance(doc, "t.json"), InputError);
}

TEST(JumpGeometry, RasterAgreesWithThePointPredicate) {
  // Random simple polygons (triangles and convex quadrilaterals with slanted edges, some with
  // huge slopes), every lattice point of the box compared.
  support::Rng rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    LatticePolygon p;
    const int n = 3 + int(rng.below(2));
    do {
      p.clear();
      for (int v = 0; v < n; ++v) p.push_back({rng.between(-12, 12), rng.between(-12, 12)});
    } while (!is_simple_polygon(p));
    JumpInstance i;
    i.start = {-14, -14}, i.goal = {14, 14}, i.polygons = {p};
    const JumpGrid grid = rasterise(i);
    for (std::int64_t y = grid.y0; y < grid.y0 + grid.height; ++y)
      for (std::int64_t x = grid.x0; x < grid.x0 + grid.width; ++x)
        ASSERT_EQ(grid.is_free({x, y}), !in_closed_polygon({x, y}, p)) << "trial " << trial << " at " << x << "," << y;
  }
}

TEST(JumpGeometry, LongThinSlantedStripRepeatsPeriodically) {
  // App. D: the lattice points cut out by a thin slanted polygon repeat with the period of its
  // slope. The strip 0 <= 7y - 2x <= 1 (a thin parallelogram) holds the points of the lattice
  // lines 7y - 2x = 0 and = 1, which repeat every (7, 2).
  const LatticePolygon strip{{0, 0}, {7000, 2000}, {6999, 2000}, {-1, 0}};
  ASSERT_TRUE(is_simple_polygon(strip));
  JumpInstance i;
  i.start = {-5, -5}, i.goal = {7005, 2005}, i.polygons = {strip};
  const JumpGrid grid = rasterise(i, "strip", std::uint64_t{1} << 26);
  for (std::int64_t x = 0; x <= 6990; ++x)
    for (std::int64_t y = 0; y <= 2000; ++y) {
      const std::int64_t l = 7 * y - 2 * x;
      if (l < -7 || l > 8) continue;
      ASSERT_EQ(!grid.is_free({x, y}), in_closed_polygon({x, y}, strip));
      ASSERT_EQ(grid.is_free({x, y}), grid.is_free({x + 7, y + 2}));
    }
}

TEST(JumpGeometry, ObstacleIndexAgreesWithTheLinearScan) {
  support::Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    JumpInstance i;
    i.start = {-30, -30}, i.goal = {30, 30};
    for (int n = 0; n < 12; ++n) {
      const std::int64_t x = rng.between(-28, 20), y = rng.between(-28, 20);
      LatticePolygon p{{x, y}, {x + rng.between(1, 30), y}, {x, y + rng.between(1, 8)}};
      bool clash = false;
      for (const auto& q : i.polygons) clash = clash || !closed_polygons_disjoint(p, q);
      if (!clash) i.polygons.push_back(p);
    }
    const ObstacleIndex index(i);
    for (std::int64_t y = -31; y <= 31; ++y)
      for (std::int64_t x = -31; x <= 31; ++x) ASSERT_EQ(index.blocked({x, y}), is_blocked(i, {x, y}));
  }
}

TEST(JumpGeometry, BoxTooLargeRefused) {
  JumpInstance i;
  i.start = {0, 0}, i.goal = {std::int64_t{1} << 40, std::int64_t{1} << 40};
  EXPECT_THROW(rasterise(i, "big.json"), InputError);
}

}  // namespace
}  // namespace footlab::reductions
