// The checks (a)-(c) of a sampled walk (motion_checks.hpp) and the support polygon, on random
// raw and smoothed walks, and each shown able to fail.
#include <gtest/gtest.h>

#include "planners/wpg/motion_checks.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/support_polygon.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }
std::vector<Sample> samples(const Sequence& seq) { return sample(R(), seq, R().gait.sample_dt); }

std::vector<Eigen::Vector3d> as_vectors(const std::vector<Placement>& steps) {
  std::vector<Eigen::Vector3d> v;
  for (const Placement& p : steps) v.emplace_back(p.x, p.y, p.yaw);
  return v;
}

// Random walks with the steps of a typical walk (feet 0.17-0.25 m apart, forward -0.1-0.25 m,
// turning by up to 15 deg), a fixed seed per walk.
std::vector<Placement> typical_steps(support::Rng& rng, Side first, int transitions) {
  std::vector<Placement> s;
  for (int i = 0; i < transitions; ++i) {
    const double sign = robot::lateral_sign(robot::other(first)) * (i % 2 == 0 ? 1 : -1);
    s.push_back({rng.uniform(-0.1, 0.25), sign * rng.uniform(0.17, 0.25), sign * rng.uniform(-15, 15) * 3.14159265358979 / 180});
  }
  return s;
}

TEST(MotionChecks, RawAndSmoothedWalksPassAllThree) {
  const robot::SelfCollision collision(R());
  support::Rng rng(11);
  for (int i = 0; i < 6; ++i) {
    const Side first = i % 2 == 0 ? Side::left : Side::right;
    const std::vector<Placement> steps = typical_steps(rng, first, 4);
    Sequence seq = make_walk(R(), first, steps);
    for (int smoothed = 0; smoothed < 2; ++smoothed) {
      if (smoothed) smooth(R(), seq, kinematic_check(R(), collision));
      const std::vector<Sample> s = samples(seq);
      const CentralZmpCheck a = central_zmp_check(R(), s);
      EXPECT_LT(a.max_error, 2e-4) << "walk " << i << " smoothed " << smoothed << " at " << a.at;
      const SlideCheck b = slide_check(R(), s);
      EXPECT_EQ(b.violations, 0u) << "walk " << i << " smoothed " << smoothed << " at " << b.at;
      EXPECT_GE(b.min_height_moving, R().gait.h_clear - 1e-12);
      const LandingCheck c = landing_check(s, first, as_vectors(steps));
      EXPECT_TRUE(c.ok()) << c.expected << " " << c.found << " " << c.max_position_error << " " << c.max_ground_motion;
      EXPECT_GE(min_zmp_support_margin(R(), seq).min_margin, R().gait.zmp_margin) << "walk " << i;
    }
  }
}

TEST(MotionChecks, RandomOverlapsKeepThePendulumExactAtEverySample) {  // (4.23) across every junction
  // (4.23)'s premise: one pendulum height (the waist kept at its height), then any overlap.
  const robot::Robot constant = constant_waist(R());
  support::Rng rng(5);
  for (int i = 0; i < 8; ++i) {
    Sequence seq = make_walk(constant, Side::right, random_steps(rng, Side::right, 3));
    randomise_overlaps(rng, seq);
    EXPECT_LT(central_zmp_check(constant, sample(constant, seq, constant.gait.sample_dt)).max_error, 2e-4);
  }
}

TEST(MotionChecks, TheThesisFormFailsTheCentralCheckAtItsJunctions) {
  const std::vector<Placement> steps = {{0.2, -0.19, 0}, {0.2, 0.19, 0}};
  const Sequence thesis = make_walk(R(), Side::left, steps, BoundarySolve::closed_form);
  const CentralZmpCheck a = central_zmp_check(R(), samples(thesis));
  EXPECT_GT(a.max_error, 1e-2);
  // The largest error sits on a half-step boundary (a CoM velocity jump).
  const std::vector<double> b = thesis.breakpoints();
  double nearest = 1e9;
  for (double t : b) nearest = std::min(nearest, std::abs(t - a.at));
  EXPECT_LE(nearest, R().gait.sample_dt + 1e-9);
}

TEST(MotionChecks, SlidingAndWrongLandingsAreCaught) {
  const std::vector<Placement> steps = {{0.2, -0.19, 0}, {0.2, 0.19, 0}};
  Sequence seq = make_walk(R(), Side::left, steps);
  // An upward -> downward overlap beyond its bound: the foot comes down while still moving.
  seq.set_overlap(1, R().gait.T * 0.95);
  const std::vector<Sample> s = samples(seq);
  EXPECT_GT(slide_check(R(), s).violations, 0u);
  // Landings compared with other steps.
  const Sequence raw = make_walk(R(), Side::left, steps);
  std::vector<Eigen::Vector3d> wrong = as_vectors(steps);
  wrong[1].x() += 0.01;
  EXPECT_TRUE(landing_check(samples(raw), Side::left, as_vectors(steps)).ok());
  EXPECT_FALSE(landing_check(samples(raw), Side::left, wrong).ok());
}

TEST(SupportPolygon, HullOfTheFeetOnTheGroundAndSignedDistance) {
  State s;
  s.foot[0] << 0, -0.1, 0, 0;
  s.foot[1] << 0, 0.1, 0, 0;
  const double L = R().legs.foot_length / 2, W = R().legs.foot_width / 2;
  EXPECT_EQ(support_polygon(R(), s).size(), 4u);  // two aligned rectangles: one rectangle
  s.zmp = {0, 0};
  EXPECT_NEAR(zmp_support_margin(R(), s), L, 1e-12);  // nearest edges are the front and back
  s.zmp = {0, 0.1 + W + 0.02};
  EXPECT_NEAR(zmp_support_margin(R(), s), -0.02, 1e-12);
  s.foot[1][2] = 0.01;  // the left foot lifts: the right sole alone
  s.zmp = {0, 0};
  EXPECT_NEAR(zmp_support_margin(R(), s), -(0.1 - W), 1e-12);
}

TEST(HalfStep, StartsAndEndsAtRestExactly) {
  support::Rng rng(2);
  for (int i = 0; i < 50; ++i) {
    const Placement g{rng.uniform(-0.3, 0.3), rng.uniform(-0.35, -0.05), rng.uniform(-0.5, 0.5)};
    for (HalfStepKind kind : {HalfStepKind::upward, HalfStepKind::downward}) {
      const HalfStep h(R(), kind, Side::left, {rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-3, 3)}, g);
      for (double t : {0.0, h.duration()}) {
        EXPECT_EQ(h.at(t).com_velocity.norm(), 0.0);
        EXPECT_EQ(h.at(t).com_acceleration.norm(), 0.0);
        EXPECT_LT((h.at(t).zmp - h.at(t).com).norm(), 1e-15);
      }
    }
  }
}

}  // namespace
}  // namespace footlab::planners::wpg
