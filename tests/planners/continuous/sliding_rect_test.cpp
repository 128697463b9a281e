// The sliding rectangle's intervals against the point-wise predicates of obstacles.hpp: at many
// values of s along random lines, "s is in the meeting interval" must equal rects_overlap or
// rect_meets_polygon (which tests edges crossing, not separating axes) of the rectangle placed
// at s, and "s is in the bounds interval" must equal rect_inside_bounds.
#include <gtest/gtest.h>

#include <cmath>

#include "planners/continuous/sliding_rect.hpp"
#include "support/rng.hpp"

namespace footlab::planners::continuous {
namespace {

OrientedRect placed(const SlidingRect& r, double s) { return {r.c0 + s * r.e, r.u, r.half_x, r.half_y}; }
bool contains(Interval i, double s) { return !i.empty() && s >= i.lo && s <= i.hi; }

SlidingRect random_sliding(support::Rng& rng) {
  const double a = rng.uniform(-M_PI, M_PI), b = rng.uniform(-M_PI, M_PI);
  const Vec2 u{std::cos(a), std::sin(a)};
  return {{rng.uniform(-1, 1), rng.uniform(-1, 1)}, rng.uniform(0.2, 1.5) * Vec2{std::cos(b), std::sin(b)}, u, {-u.y, u.x},
          rng.uniform(0.05, 0.3), rng.uniform(0.05, 0.3)};
}

TEST(SlidingRect, MeetingIntervalAgreesWithTheOverlapTests) {
  support::Rng rng(11);
  int inside = 0, outside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const SlidingRect r = random_sliding(rng);
    const double yaw = rng.uniform(-M_PI, M_PI);
    const OrientedRect box(Rect{{rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 0.5)}, yaw, rng.uniform(0.05, 0.4), rng.uniform(0.05, 0.4)});
    const ConvexPolygon p = convex_polygon(box);
    const std::array<Vec2, 4> c = box.corners();
    const std::vector<Vec2> corners(c.begin(), c.end());
    const Interval m = meeting_interval(r, p);
    for (int k = 0; k <= 400; ++k) {
      const double s = -2 + 4.0 * k / 400;
      // Away from the interval's ends by more than rounding, both tests must agree.
      if (!m.empty() && (std::abs(s - m.lo) < 1e-9 || std::abs(s - m.hi) < 1e-9)) continue;
      const bool meets = contains(m, s);
      EXPECT_EQ(meets, rects_overlap(placed(r, s), box)) << "trial " << trial << " s " << s;
      EXPECT_EQ(meets, rect_meets_polygon(placed(r, s), corners)) << "trial " << trial << " s " << s;
      (meets ? inside : outside) += 1;
    }
    if (!m.empty() && std::isfinite(m.lo)) {  // just outside the interval: free
      EXPECT_FALSE(rects_overlap(placed(r, m.lo - 1e-7), box));
      EXPECT_FALSE(rects_overlap(placed(r, m.hi + 1e-7), box));
    }
  }
  EXPECT_GT(inside, 1000);
  EXPECT_GT(outside, 1000);
}

TEST(SlidingRect, BoundsIntervalAgreesWithInsideBounds) {
  support::Rng rng(12);
  Obstacles o;
  o.xmin = -1, o.xmax = 1.5, o.ymin = -0.8, o.ymax = 1;
  int inside = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const SlidingRect r = random_sliding(rng);
    const Interval b = inside_bounds_interval(r, o);
    for (int k = 0; k <= 200; ++k) {
      const double s = -2 + 4.0 * k / 200;
      if (!b.empty() && (std::abs(s - b.lo) < 1e-9 || std::abs(s - b.hi) < 1e-9)) continue;
      EXPECT_EQ(contains(b, s), rect_inside_bounds(placed(r, s), o)) << "trial " << trial << " s " << s;
      inside += contains(b, s);
    }
  }
  EXPECT_GT(inside, 1000);
}

TEST(SlidingRect, ConvexHullOfAnLShape) {
  // An L of 6 vertices (one reflex) and a point inside: the hull is the 5 convex corners.
  const ConvexPolygon h = convex_hull({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0.5, 0.5}});
  ASSERT_EQ(h.vertices.size(), 5u);
  for (const Vec2& v : h.vertices) EXPECT_FALSE(v.x == 1 && v.y == 1);
  for (std::size_t i = 0; i < h.vertices.size(); ++i) {  // counter-clockwise, unit outward normals
    const Vec2 a = h.vertices[i], b = h.vertices[(i + 1) % h.vertices.size()];
    EXPECT_GT(cross(b - a, h.vertices[(i + 2) % h.vertices.size()] - a), 0);
    EXPECT_NEAR(norm(h.normals[i]), 1, 1e-12);
    EXPECT_LT(dot(h.normals[i], h.centre - a), 0);
  }
}

TEST(SlidingRect, LongestFreeMidpoint) {
  std::vector<Interval> blocked = {{0.5, 0.6}, {-2, -0.5}, {0.55, 0.9}};
  EXPECT_DOUBLE_EQ(*longest_free_midpoint({-1, 1}, blocked), 0);  // (-0.5, 0.5) beats (0.9, 1)
  blocked = {{-2, 0.2}, {0.1, 2}};
  EXPECT_FALSE(longest_free_midpoint({-1, 1}, blocked));
  blocked = {};
  EXPECT_DOUBLE_EQ(*longest_free_midpoint({0, 1}, blocked), 0.5);
  EXPECT_FALSE(longest_free_midpoint(Interval{}, blocked));
  blocked = {{0.7, 5}};  // touching the end leaves (0, 0.7)
  EXPECT_DOUBLE_EQ(*longest_free_midpoint({0, 1}, blocked), 0.35);
}

}  // namespace
}  // namespace footlab::planners::continuous
