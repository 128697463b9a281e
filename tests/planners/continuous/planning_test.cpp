// Phases 1 and 2 on small in-memory scenes: OMPL planners on Φ's space, the validity of the
// returned paths at the construction margin, Algorithm 4's footprints under the exact checker,
// a closed room, and the validity checker against a brute-force check.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "planners/continuous/benchmark.hpp"
#include "planners/continuous/long_steps.hpp"
#include "planners/continuous/motion.hpp"
#include "planners/continuous/phase_one.hpp"
#include "planners/continuous/steps.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::planners::continuous {
namespace {

ObstacleBox box(double x, double y, double lx, double ly, double height, double yaw = 0, double bottom = 0) {
  return {{x, y, bottom + height / 2}, {lx, ly, height}, yaw};
}

// 3 m x 2 m: a tall wall with a 1.3 m gap, a hole, and a low box.
Obstacles corridor() {
  Obstacles o;
  o.xmin = 0, o.xmax = 3, o.ymin = 0, o.ymax = 2;
  o.boxes = {box(1.5, 0.2, 0.2, 0.4, 1.0), box(1.5, 1.85, 0.2, 0.3, 1.0), box(2.2, 1.5, 0.3, 0.3, 0.1)};
  o.holes = {{{0.6, 1.5}, {0.9, 1.5}, {0.9, 1.9}, {0.6, 1.9}}};
  return o;
}

ValidityOptions margin(double m) {
  ValidityOptions v;
  v.margin = m;
  return v;
}

const FootPose kStart{{0.4, 0.8}, 0};
const GoalDisk kGoal{{2.6, 1.0}, 0.15};

TEST(PhaseOne, RrtConnectFindsAValidPathAndAlgorithm4FollowsIt) {
  const ContinuousModel& m = default_continuous_model();
  const Obstacles o = corridor();
  const Validity planning(m, o, margin(m.planning_margin)), construction(m, o, margin(m.construction_margin));
  const auto start = start_config(planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  PhaseOneOptions opt;
  opt.time_limit = 10;
  const PhaseOneResult r = plan_phase_one(planning, *start, kGoal, opt);
  ASSERT_TRUE(r.found) << r.status;
  ASSERT_GE(r.path.size(), 2u);
  // Every state, and states between them at OMPL's resolution, valid at the construction margin.
  const PathFunction s(m, r.path);
  for (int i = 0; i <= 2000; ++i) EXPECT_TRUE(construction.valid(s.at(i / 2000.0))) << "t = " << i / 2000.0;
  for (const PhiConfig& c : r.path) EXPECT_TRUE(construction.valid(c));

  const StepsResult steps = set_all_steps(construction, s, kGoal, {robot::Side::left, kStart, 0});
  ASSERT_TRUE(steps.complete) << steps.failure;
  EXPECT_GE(steps.footprints.size(), 6u);
  EXPECT_EQ(check_footprints(construction, steps.footprints, kGoal), "");
}

// Phase 2 with steps beyond Φ: every step the raw transition admits is re-checked by the
// independent checker, the raw walk passes f_sigma and the lower boxes, and a step moved out of
// the robot's reach is refused.
TEST(PhaseTwo, StepsBeyondPhiAreExecutableAndChecked) {
  const ContinuousModel& m = default_continuous_model();
  const Obstacles o = corridor();
  const Validity planning(m, o, margin(m.planning_margin)), construction(m, o, margin(m.construction_margin));
  const robot::Robot raw = raw_step_robot(robot::default_robot(), m);
  const StepFeasibility beyond(raw, construction);
  const auto start = start_config(planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  PhaseOneOptions opt;
  opt.time_limit = 10;
  const PhaseOneResult r = plan_phase_one(planning, *start, kGoal, opt);
  ASSERT_TRUE(r.found) << r.status;
  const PathFunction s(m, r.path);
  StepsOptions with;
  with.beyond_phi = &beyond;
  const StepsResult a = set_all_steps(construction, s, kGoal, {robot::Side::left, kStart, 0}, with);
  const StepsResult b = set_all_steps(construction, s, kGoal, {robot::Side::left, kStart, 0});
  ASSERT_TRUE(a.complete) << a.failure;
  ASSERT_TRUE(b.complete) << b.failure;
  EXPECT_EQ(b.count(StepSource::beyond_phi), 0u);
  EXPECT_EQ(a.count(StepSource::phi) + a.count(StepSource::beyond_phi) + 1, a.footprints.size());
  EXPECT_LE(a.footprints.size(), b.footprints.size());
  EXPECT_EQ(check_footprints(construction, a.footprints, kGoal, &beyond), "");
  const RawStepCheck walk = check_raw_walk(raw, construction, a.footprints);
  EXPECT_EQ(walk.failure, "") << walk.worst_f_sigma;
  // A footprint of Algorithm 4 claimed to be a step beyond Φ without the test to check it, and a
  // step pushed 0.6 m ahead of its support, are refused.
  std::vector<Footprint> f = a.footprints;
  ASSERT_GE(f.size(), 3u);
  f[2].source = StepSource::beyond_phi;
  EXPECT_NE(check_footprints(construction, f, kGoal), "");
  EXPECT_EQ(check_footprints(construction, f, kGoal, &beyond), "");  // every step of `a` is executable
  f[2].pose.p = f[1].pose.p + geometry::rotate(Vec2{0.6, f[2].foot == robot::Side::left ? 0.2 : -0.2}, f[1].pose.theta);
  f[2].pose.theta = f[1].pose.theta;
  EXPECT_FALSE(beyond.executable(f[1], f[2].pose));
}

// The planners that need a projection (KPIECE1, SBL) and the others, on the corridor's floor
// without its wall.
TEST(PhaseOne, ProjectionPlannersRunByName) {
  const ContinuousModel& m = default_continuous_model();
  Obstacles o = corridor();
  o.boxes.erase(o.boxes.begin(), o.boxes.begin() + 2);
  const Validity planning(m, o, margin(m.planning_margin));
  const auto start = start_config(planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  for (const char* name : {"kpiece", "sbl", "prm", "rrtstar"}) {
    PhaseOneOptions opt;
    opt.planner = name;
    opt.time_limit = name == std::string("rrtstar") ? 3 : 10;
    const PhaseOneResult r = plan_phase_one(planning, *start, kGoal, opt);
    EXPECT_TRUE(r.found) << name << ": " << r.status;
    // Φ's radius is the default range of the RRT family only; PRM has no range.
    if (name == std::string("prm")) EXPECT_FALSE(r.range);
    else if (name == std::string("rrtstar")) EXPECT_EQ(r.range, m.phi.r);
    else EXPECT_GT(r.range.value_or(0), 2 * m.phi.r) << name << ": OMPL's default range";
  }
}

// ch6-planners' benchmark: the planners run in rounds, and the rounds are one experiment of the
// OMPL log, every planner with all its runs and the run count, as Planner Arena reads it.
TEST(Benchmark, RoundsMakeOneExperimentOfAllRuns) {
  const ContinuousModel& m = default_continuous_model();
  Obstacles o = corridor();
  o.boxes.erase(o.boxes.begin(), o.boxes.begin() + 2);
  const Checkers checkers(m, o);
  const auto start = start_config(checkers.planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  BenchmarkRequest request;
  request.experiment = "corridor floor";
  request.planners = {"rrtconnect", "kpiece"};
  request.runs = 3;
  request.time_limit = 5;
  const std::filesystem::path log = std::filesystem::temp_directory_path() / "footlab_rounds_test.log";
  const BenchmarkExperiment e = run_benchmark(checkers, *start, {robot::Side::left, kStart, 0}, kGoal, request, log);
  for (const std::string& name : request.planners) {
    ASSERT_EQ(e.runs.at(name).size(), 3u) << name;
    for (const BenchmarkRun& r : e.runs.at(name)) EXPECT_TRUE(r.solved && r.steps_complete) << name;
  }
  std::ifstream in(log);
  std::stringstream text;
  text << in.rdbuf();
  const std::string s = text.str();
  EXPECT_NE(s.find("\n3 runs per planner\n"), std::string::npos) << s.substr(0, 600);
  std::size_t planners_with_three_runs = 0;
  for (std::size_t at = s.find("\n3 runs\n"); at != std::string::npos; at = s.find("\n3 runs\n", at + 1)) ++planners_with_three_runs;
  EXPECT_EQ(planners_with_three_runs, 2u);
  std::filesystem::remove(log);
}

// The range bounds every extension: consecutive states of RRT-Connect's path (not turned along
// the motion) are at most that far apart in the space's metric (OMPL's SE2 weighs θ by 1/2, δ
// is weighted by r/2); by default the range is Φ's radius.
TEST(PhaseOne, RangeBoundsEveryExtension) {
  const ContinuousModel& m = default_continuous_model();
  const Validity planning(m, corridor(), margin(m.planning_margin));
  const auto start = start_config(planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  for (const double range : {0.0, 0.1}) {
    PhaseOneOptions opt;
    opt.time_limit = 10;
    opt.orient = false;
    opt.range = range;
    const PhaseOneResult r = plan_phase_one(planning, *start, kGoal, opt);
    ASSERT_TRUE(r.found) << r.status;
    const double expected = range > 0 ? range : m.phi.r;
    ASSERT_TRUE(r.range);
    EXPECT_EQ(*r.range, expected);
    double longest = 0;
    for (std::size_t i = 1; i < r.path.size(); ++i) {
      const PhiConfig &a = r.path[i - 1], &b = r.path[i];
      longest = std::max(longest, std::hypot(b.c.x - a.c.x, b.c.y - a.c.y) + std::abs(b.theta - a.theta) / 2 +
                                      m.phi.r / 2 * std::abs(b.delta - a.delta));
    }
    EXPECT_LE(longest, expected + 1e-9) << "range " << expected;
    EXPECT_GE(r.path.size(), static_cast<std::size_t>(2.2 / expected)) << "the corridor is 2.2 m long";
  }
}

TEST(PhaseOne, ClosedRoomHasNoPath) {
  const ContinuousModel& m = default_continuous_model();
  Obstacles o = corridor();
  o.boxes.push_back(box(1.0, 1.0, 0.1, 2.0, 1.2));  // a full-height wall across the floor
  const Validity planning(m, o, margin(m.planning_margin));
  const auto start = start_config(planning, kStart, robot::Side::left);
  ASSERT_TRUE(start);
  PhaseOneOptions opt;
  opt.time_limit = 1;
  EXPECT_FALSE(plan_phase_one(planning, *start, kGoal, opt).found);
}

TEST(PhaseOne, UnknownPlannerIsAnInputError) {
  const ContinuousModel& m = default_continuous_model();
  const Validity planning(m, corridor(), margin(m.planning_margin));
  PhaseOneOptions opt;
  opt.planner = "dijkstra";
  EXPECT_THROW(plan_phase_one(planning, *start_config(planning, kStart, robot::Side::left), kGoal, opt), InputError);
}

// Brute force: a dense grid of poses over each part (2 cm, 5 yaws), each lower box tested by
// sampling its floor rectangle's points against the boxes' rectangles and the holes' polygons
// (point tests only), and the upper box by the separating-axis test on the floor plus heights.
bool point_in_rect(Vec2 p, const Rect& r) {
  const Vec2 q = rotate(p - r.centre, -r.yaw);
  return std::abs(q.x) <= r.half_x && std::abs(q.y) <= r.half_y;
}
bool point_in_polygon(Vec2 p, const std::vector<Vec2>& poly) {
  double winding = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Vec2 a = poly[i] - p, b = poly[(i + 1) % poly.size()] - p;
    winding += std::atan2(cross(a, b), dot(a, b));
  }
  return std::abs(winding) > M_PI;
}
bool brute_lower_free(const Validity& v, const FootPose& f) {
  const Rect r = v.lower_rect(f);
  for (int i = 0; i <= 12; ++i)
    for (int j = 0; j <= 8; ++j) {
      const Vec2 p = r.centre + rotate({r.half_x * (2.0 * i / 12 - 1), r.half_y * (2.0 * j / 8 - 1)}, r.yaw);
      const Obstacles& o = v.obstacles();
      if (p.x < o.xmin || p.x > o.xmax || p.y < o.ymin || p.y > o.ymax) return false;
      for (const ObstacleBox& b : o.boxes)
        if (b.bottom() < v.model().h_m && point_in_rect(p, footprint(b))) return false;
      for (const auto& h : o.holes)
        if (point_in_polygon(p, h)) return false;
    }
  return true;
}
// The upper box's floor rectangle (grown by the margin), sampled along its edges, over the floor.
bool brute_upper_over_floor(const Validity& v, const PhiConfig& c) {
  const ContinuousModel& m = v.model();
  const double hx = m.upper.length / 2 + v.options().margin, hy = m.upper.width / 2 + v.options().margin;
  const Vec2 centre = c.c + rotate({m.upper.centre_x, 0}, c.theta);
  const Obstacles& o = v.obstacles();
  for (int i = 0; i <= 20; ++i)
    for (const double s : {-1.0, 1.0})
      for (const Vec2 q : {Vec2{hx * (i / 10.0 - 1), s * hy}, Vec2{s * hx, hy * (i / 10.0 - 1)}}) {
        const Vec2 p = centre + rotate(q, c.theta);
        if (p.x < o.xmin || p.x > o.xmax || p.y < o.ymin || p.y > o.ymax) return false;
      }
  return true;
}
bool brute_part_free(const Validity& v, const PhiConfig& c, Part part) {
  const double r = v.model().phi.r;
  for (double x = -r; x <= r; x += 0.02)
    for (double y = -r; y <= r; y += 0.02)
      for (int k = -2; k <= 2; ++k) {
        const FootPose f{c.c + Vec2{x, y}, c.theta + k * v.model().phi.yaw_tolerance / 2};
        if (v.pose_in_part(c, part, f) && brute_lower_free(v, f)) return true;
      }
  return false;
}

TEST(Validity, AgreesWithBruteForce) {
  const ContinuousModel& m = default_continuous_model();
  const Obstacles o = corridor();
  ValidityOptions nocache = margin(m.planning_margin);
  nocache.cache_size = 0;
  const Validity v(m, o, nocache);
  support::Rng rng(3);
  int agree = 0, valid = 0, missed = 0, n = 300;
  for (int i = 0; i < n; ++i) {
    // Φ's centre where its upper box fits the floor at some orientation (half its diagonal from the edges, about).
    const PhiConfig c{{rng.uniform(0.3, 2.7), rng.uniform(0.3, 1.7)}, rng.uniform(-M_PI, M_PI), rng.uniform(-m.phi.delta_max, m.phi.delta_max)};
    const Verdict verdict = v.check(c);
    if (verdict.valid) {
      ++valid;
      // The certificate: two poses of the parts whose lower boxes the brute force finds free.
      EXPECT_TRUE(v.pose_in_part(c, Part::left, *verdict.left) && brute_lower_free(v, *verdict.left));
      EXPECT_TRUE(v.pose_in_part(c, Part::right, *verdict.right) && brute_lower_free(v, *verdict.right));
    }
    // The upper box against the tall boxes is the checker's FCL test; over the floor, sampled here.
    EXPECT_EQ(v.upper_box_free(c), v.upper_box_free(c) && brute_upper_over_floor(v, c));
    const bool brute = brute_upper_over_floor(v, c) && v.upper_box_free(c) && brute_part_free(v, c, Part::left) &&
                       brute_part_free(v, c, Part::right);
    agree += verdict.valid == brute;
    missed += brute && !verdict.valid;
  }
  EXPECT_GT(valid, n / 5) << valid;
  EXPECT_GE(agree, n * 95 / 100) << agree << " of " << n;
  // The rows search whole lines of each part: a configuration that the grid finds free is
  // found free (the checker may find more: the grid's 2 cm miss thin free stretches).
  EXPECT_LE(missed, n / 100) << missed << " of " << n;
}

// The upper box stays over the floor (§6.7.1: it holds the robot above h_m, and the floor's bounds
// are walls): Φ along the corridor's south edge, its lower boxes inside the floor, is invalid while
// its upper box (0.99 m wide across Φ's axis) overhangs the edge, and valid on a wider floor.
TEST(Validity, UpperBoxStaysOverTheFloor) {
  const ContinuousModel& m = default_continuous_model();
  ValidityOptions nocache = margin(m.planning_margin);
  nocache.cache_size = 0;
  Obstacles narrow = corridor(), wide = corridor();
  wide.ymin = -1;
  const Validity on_narrow(m, narrow, nocache), on_wide(m, wide, nocache);
  const double half_across = m.upper.width / 2 + m.planning_margin;
  // Φ's centre 5 cm closer to the edge than the upper box's half width: it overhangs by 5 cm.
  const PhiConfig c{{0.8, half_across - 0.05}, 0, 0};
  const Verdict before = on_wide.check(c);
  ASSERT_TRUE(before.valid);
  // Both certificate poses are free on the narrow floor too: only the upper box changes the answer.
  EXPECT_TRUE(on_narrow.lower_box_free(*before.left));
  EXPECT_TRUE(on_narrow.lower_box_free(*before.right));
  const Verdict after = on_narrow.check(c);
  EXPECT_FALSE(after.upper_free);
  EXPECT_FALSE(after.valid);
  // 1 mm clear of the edge it is valid again; turned by 90° (the box's 0.69 m along y) as well.
  EXPECT_TRUE(on_narrow.valid({{0.8, half_across + 0.001}, 0, 0}));
  EXPECT_TRUE(on_narrow.valid({{0.8, half_across - 0.05}, M_PI / 2, 0}));
  // Turned by 45°, a corner crosses the west edge by 2 cm; 1 cm clear of it, the box is free.
  const double reach_x = (m.upper.length / 2 + m.planning_margin + half_across) * std::cos(M_PI / 4);
  const double x0 = reach_x - m.upper.centre_x * std::cos(M_PI / 4);  // Φ's x that puts the corner on the edge
  EXPECT_FALSE(on_narrow.upper_box_free({{x0 - 0.02, 1.0}, M_PI / 4, 0}));
  EXPECT_TRUE(on_narrow.upper_box_free({{x0 + 0.01, 1.0}, M_PI / 4, 0}));
}

// Why phase 1 cannot cross a low wall that spans the floor (examples/room-wall.json): a part of Φ
// reaches (1 + δ_max) times its chord (0.21 m) along Φ's axis and 3.75 cm across it, and its feet
// point along the axis (within 7°); the foot positions whose lower box meets the wall form a band
// 0.04 + 0.26 + 0.02 m wide along the foot, 0.04 + 0.18 + 0.02 m across it (construction margin).
// So a part never holds free poses on both sides of the wall, and along a valid path each part
// stays on its side. Checked on a grid of configurations over the wall (with r = 0.5 the parts
// straddle it and this test fails).
TEST(Validity, APartNeverStraddlesALowWall) {
  const ContinuousModel& m = default_continuous_model();
  Obstacles o;
  o.xmin = 0, o.xmax = 4, o.ymin = 0, o.ymax = 4;
  o.boxes = {box(2.0, 2.0, 4.0, 0.04, 0.12)};
  ValidityOptions nocache = margin(m.construction_margin);
  nocache.cache_size = 0;
  const Validity v(m, o, nocache);
  std::size_t valid = 0, poses = 0;
  for (double y = 1.6; y <= 2.4; y += 0.01)
    for (int k = 0; k < 24; ++k)
      for (const double delta : {-m.phi.delta_max, 0.0, m.phi.delta_max}) {
        const PhiConfig c{{2.0, y}, k * M_PI / 12, delta};
        valid += v.valid(c);
        for (const Part part : {Part::left, Part::right}) {
          int sides = 0;  // bit 0: a free pose south of the wall, bit 1: north
          for (const FootPose& f : v.candidates(c, part))
            for (const double yaw : {c.theta - m.phi.yaw_tolerance, c.theta, c.theta + m.phi.yaw_tolerance}) {
              const FootPose g{f.p, yaw};
              if (!v.lower_box_free(g)) continue;
              ++poses;
              sides |= v.lower_rect(g).centre.y < 2.0 ? 1 : 2;
            }
          EXPECT_NE(sides, 3) << "y " << y << " theta " << k * 15 << "° delta " << delta;
        }
      }
  EXPECT_GT(valid, 100u);  // the grid reaches both sides of the wall
  EXPECT_GT(poses, 10000u);
}

TEST(Validity, CacheHitsAlongASegment) {
  const ContinuousModel& m = default_continuous_model();
  const Validity v(m, corridor(), margin(m.planning_margin));
  for (int i = 0; i <= 100; ++i) v.valid({{0.4 + 0.5 * i / 100, 0.8}, 0.1 * i / 100, 0});
  EXPECT_GT(v.stats().cache_hits, 150u);
}

}  // namespace
}  // namespace footlab::planners::continuous
