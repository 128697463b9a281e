// Visibility graph and flea planning (§6.1): hand-computed paths, edge cases, and the checker
// rejecting tampered plans.
#include <cmath>

#include <gtest/gtest.h>

#include "geometry/environment.hpp"
#include "geometry/flea.hpp"
#include "geometry/visibility.hpp"

using namespace footlab;
using namespace footlab::geometry;

namespace {
Environment env_of(const std::string& json) {
  return environment_from_json(support::parse_json(json, "env.json"), "env.json");
}
const char* kSquare = R"({"start": [0, 0], "goal": [6, 0], "polygons": [[[2, -1], [4, -1], [4, 1], [2, 1]]]})";
}  // namespace

TEST(Visibility, StraightLineWithoutObstacles) {
  auto env = env_of(R"({"start": [0, 0], "goal": [3, 4], "polygons": []})");
  auto sp = shortest_disk_path(shrink_all(env, 0.5), env.start_d(), env.goal_d());
  ASSERT_TRUE(sp.found);
  EXPECT_DOUBLE_EQ(sp.length, 5.0);
}

TEST(Visibility, PathBendsAroundTheShrunkSquare) {
  // Square [2,4]x[-1,1], radius 1/2: shrunk square [2.5,3.5]x[-0.5,0.5]; by symmetry the path
  // (0,0) -> (2.5, ±0.5) -> (3.5, ±0.5) -> (6,0).
  auto env = env_of(kSquare);
  auto sp = shortest_disk_path(shrink_all(env, 0.5), env.start_d(), env.goal_d());
  ASSERT_TRUE(sp.found);
  EXPECT_NEAR(sp.length, 2 * std::hypot(2.5, 0.5) + 1, 1e-12);
  ASSERT_EQ(sp.path.size(), 4u);
  EXPECT_NEAR(std::abs(sp.path[1].y), 0.5, 1e-12);
}

TEST(Visibility, CollinearVerticesGiveTheSamePath) {
  auto env = env_of(R"({"start": [0, 0], "goal": [6, 0], "polygons": [[[2, -1], [3, -1], [4, -1], [4, 0], [4, 1], [3, 1], [2, 1], [2, 0]]]})");
  auto sp = shortest_disk_path(shrink_all(env, 0.5), env.start_d(), env.goal_d());
  ASSERT_TRUE(sp.found);
  EXPECT_NEAR(sp.length, 2 * std::hypot(2.5, 0.5) + 1, 1e-12);
}

TEST(Visibility, SegmentsThroughTheArcRegionAreClearOnlyInsideTheDisk) {
  // L-shape with its reflex vertex at (2, 2): P'(1/2) keeps the points at distance >= 1/2 from it.
  auto env = env_of(R"({"start": [-1, -1], "goal": [5, 5], "polygons": [[[0, 0], [4, 0], [4, 2], [2, 2], [2, 4], [0, 4]]]})");
  auto shrunk = shrink(env.polygons[0], 0.5);
  // A chord of the circle about (2, 2) inside the polygon: clear (every point within 1/2 of it).
  Vec2 a{2 - 0.5 * std::cos(0.3), 2 - 0.5 * std::sin(0.3)}, b{2 - 0.5 * std::sin(0.3), 2 - 0.5 * std::cos(0.3)};
  EXPECT_TRUE(segment_clear(shrunk, a, b));
  // From the reflex vertex to the arc: clear, touching P' at its end only.
  Vec2 t{2 - 0.5 / std::sqrt(2.0), 2 - 0.5 / std::sqrt(2.0)};
  EXPECT_TRUE(segment_clear(shrunk, {2, 2}, t));
  // Along the tangent of the arc: the arc is concave seen from the free side, so the tangent
  // leaves the disk into P' at once.
  EXPECT_FALSE(segment_clear(shrunk, t, t + Vec2{0.1, -0.1}));
  // Entering past the arc: not clear.
  EXPECT_FALSE(segment_clear(shrunk, {2, 2}, {1.2, 1.2}));
}

TEST(Visibility, StartNextToAnObstacleStillPlans) {
  // The start is free but within l_max/2 of the square, between the square and its shrunk
  // obstacle's reach: the disk there is weakly collision-free.
  auto env = env_of(R"({"start": ["1.99", 0], "goal": [6, 0], "polygons": [[[2, -1], [4, -1], [4, 1], [2, 1]]]})");
  auto plan = plan_flea(env, Rational(1));
  ASSERT_TRUE(plan.found);
  EXPECT_EQ(check_flea_plan(env, plan), "");
}

TEST(Flea, PlanIsVerifiedAndBeatsNoLowerBound) {
  auto env = env_of(kSquare);
  auto plan = plan_flea(env, Rational(1));
  ASSERT_TRUE(plan.found);
  EXPECT_EQ(check_flea_plan(env, plan), "");
  EXPECT_GE(plan.jumps.size() - 1, plan.lower_bound_jumps);
  EXPECT_EQ(plan.lower_bound_jumps, 7u);  // ceil(2 * 2.5495 + 1) with l_max = 1
}

TEST(Flea, EmptyFieldNeedsExactlyCeilDistanceJumps) {
  auto env = env_of(R"({"start": [0, 0], "goal": [3, 0], "polygons": []})");
  auto plan = plan_flea(env, Rational(1));
  EXPECT_EQ(plan.jumps.size() - 1, 3u);
  std::vector<Vec2> path;
  EXPECT_EQ(lattice_flea_optimum(env, Rational(1), 8, &path), 3u);
  EXPECT_EQ(check_jumps(env, Rational(1), path), "");
}

TEST(Flea, CheckerRejectsTamperedPlans) {
  auto env = env_of(kSquare);
  auto plan = plan_flea(env, Rational(1));
  ASSERT_TRUE(plan.found);
  auto inside = plan;
  inside.jumps[2] = {3, 0};  // inside the square
  EXPECT_NE(check_flea_plan(env, inside), "");
  auto boundary = plan;
  boundary.jumps[1] = {2, 0};  // on the boundary: collision
  EXPECT_NE(check_flea_plan(env, boundary).find("strictly outside"), std::string::npos);
  auto long_jump = plan;
  long_jump.jumps.erase(long_jump.jumps.begin() + 1);
  EXPECT_NE(check_flea_plan(env, long_jump).find("longer"), std::string::npos);
  auto gap = plan;
  gap.cover.erase(gap.cover.begin() + static_cast<long>(gap.cover.size() / 2));
  EXPECT_NE(check_flea_plan(env, gap), "");
  auto far_witness = plan;
  far_witness.cover[0].witness = {-5, 0};
  EXPECT_NE(check_flea_plan(env, far_witness), "");
  // The exact jump bound: a jump of length exactly l_max is allowed, a hair more is not.
  auto open = env_of(R"({"start": [0, 0], "goal": [1, 0], "polygons": []})");
  EXPECT_EQ(check_jumps(open, Rational(1), {{0, 0}, {1, 0}}), "");
  EXPECT_NE(check_jumps(open, Rational(1) - Rational(1, 1000000000), {{0, 0}, {1, 0}}), "");
}
