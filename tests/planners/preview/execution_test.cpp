#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planners/preview/execution.hpp"
#include "planners/preview/execution_timeline.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/wpg/random_walk.hpp"

namespace footlab::planners::preview {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

// Ten straight steps of 0.35 m, the longest straight stride of the transition model, the feet
// 0.19 m apart (left support first: the right foot lands on the right).
wpg::StepsFile straight_walk(double stride = 0.35) {
  wpg::StepsFile f;
  for (int i = 0; i < 10; ++i) f.steps.push_back({stride, i % 2 == 0 ? -0.19 : 0.19, 0});
  return f;
}

wpg::MotionReport checks(const Execution& w, const wpg::StepsFile& steps) {
  static const robot::SelfCollision collision(R());
  return wpg::check_motion(R(), collision, w.samples, steps.first_support, steps.steps);
}

TEST(Execution, StraightTenStepWalkPassesEveryCheckAtUnderPerrinsSecondsPerStep) {
  const wpg::StepsFile steps = straight_walk();
  const Execution w = ExecutionGenerator(R()).generate(steps);
  const wpg::MotionReport m = checks(w, steps);
  EXPECT_LE(m.zmp.max_error, 2e-4) << "at " << m.zmp.at;
  EXPECT_GE(m.min_support_margin, R().gait.zmp_margin) << "at " << m.min_support_margin_at;
  EXPECT_EQ(m.slide.violations, 0u);
  EXPECT_TRUE(m.landing.ok());
  EXPECT_EQ(m.landing.found, 11u);  // the first support foot, then ten landings
  EXPECT_TRUE(m.kinematics.feasible());
  EXPECT_LE(m.max_foot_speed, R().gait.max_swing_speed);
  EXPECT_LT(m.max_com_velocity_jump, 1e-5);  // a jump of the thesis's form: 1e-2 m/s
  EXPECT_EQ(w.samples.front().state.com_velocity.norm(), 0.0);
  EXPECT_LT(w.samples.back().state.com_velocity.norm(), 1e-9);
  EXPECT_TRUE(m.passes(R()));
  EXPECT_EQ(w.lengthened, 0.0);  // the timing as given
  // Perrin's generator: 14.34 s for 11 strides, 1.30 s a step.
  EXPECT_LE(w.seconds_per_step(steps.steps.size()), 1.30);
  // The CoM does not stop above the support foot: its forward speed stays well above 0 through
  // the middle steps (the half-steps stand still there for t1 at every half-step).
  const Phase& middle = w.timeline.phases[8];
  ASSERT_TRUE(middle.single_support);
  for (const wpg::Sample& s : w.samples)
    if (s.t >= middle.begin && s.t <= middle.end) {
      EXPECT_GT(s.state.com_velocity.x(), 0.1) << s.t;
    }
}

TEST(Execution, TooShortAStepPutsTheZmpOutsideTheSupportPolygon) {
  // Swings of 0.5 s (the gait's swing-speed bound raised, or the timeline would lengthen them to
  // keep the foot under 2 m/s) and shifts of 0.1 s: the CoM cannot follow the soles.
  robot::Robot fast = R();
  fast.gait.max_swing_speed = 10;
  ExecutionParameters p;
  p.timing.single_support = 0.5, p.timing.double_support = 0.1;
  p.timing.first_descent = p.timing.final_rise = 0.5;
  p.max_lengthenings = 0;  // as timed
  const wpg::StepsFile steps = straight_walk();
  const Execution w = ExecutionGenerator(fast, p).generate(steps);
  EXPECT_NEAR(w.seconds_per_step(steps.steps.size()), 0.71, 1e-9);
  const robot::SelfCollision collision(fast);
  const wpg::MotionReport m = wpg::check_motion(fast, collision, w.samples, steps.first_support, steps.steps);
  EXPECT_LT(m.min_support_margin, 0.0);
  EXPECT_FALSE(m.support_ok(fast));
  EXPECT_FALSE(m.passes(fast));
  // With the lengthening of the phases where the margin fails (the default), the same timing
  // becomes a walk whose ZMP stays inside, a little slower.
  p.max_lengthenings = ExecutionParameters{}.max_lengthenings;
  const Execution repaired = ExecutionGenerator(fast, p).generate(steps);
  EXPECT_GT(repaired.lengthened, 0.0);
  EXPECT_NEAR(repaired.duration, w.duration + repaired.lengthened, 1e-9);
  EXPECT_TRUE(wpg::check_motion(fast, collision, repaired.samples, steps.first_support, steps.steps).support_ok(fast));
}

TEST(Execution, ASwingTooLongForTheSpeedBoundIsLengthened) {
  ExecutionParameters p;
  p.timing.single_support = 0.5;
  const wpg::StepsFile steps = straight_walk();
  const Execution w = ExecutionGenerator(R(), p).generate(steps);
  EXPECT_LE(checks(w, steps).max_foot_speed, R().gait.max_swing_speed);
  const Phase& swing = w.timeline.phases[2];  // 0.7 m from lift-off to landing
  ASSERT_TRUE(swing.single_support);
  EXPECT_GT(swing.end - swing.begin, 0.9);
}

TEST(Execution, TheSwingFootLiftsBeforeItMovesAndLandsVertically) {
  wpg::StepsFile steps = straight_walk();
  steps.swing_heights.assign(steps.steps.size() + 1, 0.10);
  steps.swing_heights[3] = 0.20;  // one high swing
  const Execution w = ExecutionGenerator(R()).generate(steps);
  const double h_clear = R().gait.h_clear;
  double highest = 0;
  std::size_t moving = 0;
  for (const wpg::Sample& s : w.samples) {
    for (int f = 0; f < 2; ++f) {
      const Eigen::Vector4d& x = s.state.foot[f];
      const Eigen::Vector4d& v = s.state.foot_velocity[f];
      // Moving horizontally or turning (the analytic velocity, not a difference of samples).
      if (v.head<2>().norm() > 0 || v[3] != 0) {
        EXPECT_GE(x[2], h_clear - 1e-12) << "t = " << s.t;
        ++moving;
      }
      highest = std::max(highest, x[2]);
    }
  }
  EXPECT_GT(moving, 10 * 100u);
  EXPECT_NEAR(highest, 0.20, 1e-12);  // the step's own swing height
  const wpg::MotionReport m = checks(w, steps);
  EXPECT_EQ(m.slide.violations, 0u);
  EXPECT_TRUE(m.landing.ok());
}

// The swing of a turning, crossing walk passes the half-steps' via point, (0, +-via_y) beside the
// support foot with its orientation, at the middle of its horizontal motion, and stays under the
// speed bound (its longer path is given a longer swing where needed); every check passes.
TEST(Execution, TheSwingPassesTheViaPointBesideTheSupportFoot) {
  wpg::StepsFile steps;
  steps.steps = {{0.2, -0.22, 0.26}, {0.3, 0.27, -0.26}, {0.2, -0.17, 0.52}, {0.25, 0.25, 0}};
  const Execution w = ExecutionGenerator(R()).generate(steps);
  std::size_t swings = 0;
  for (const Phase& p : w.timeline.phases) {
    if (!p.single_support || p.swing_from_z != 0 || p.swing_to_z != 0) continue;
    // The middle of the horizontal motion: the samples where the foot moves, first to last.
    const int swing = static_cast<int>(robot::other(p.support));
    double first = -1, last = -1;
    for (const wpg::Sample& s : w.samples)
      if (s.t >= p.begin && s.t <= p.end && s.state.foot_velocity[swing].head<2>().norm() > 0) {
        if (first < 0) first = s.t;
        last = s.t;
      }
    ASSERT_GT(last, first);
    const double middle = (first + last) / 2;
    const auto at = std::min_element(w.samples.begin(), w.samples.end(), [&](const wpg::Sample& a, const wpg::Sample& b) {
      return std::abs(a.t - middle) < std::abs(b.t - middle);
    });
    const Placement via = via_point(R(), p.support, p.support_pose);
    const Eigen::Vector4d& foot = at->state.foot[swing];
    EXPECT_NEAR(foot[0], via.x, 0.01) << "swing " << swings;
    EXPECT_NEAR(foot[1], via.y, 0.01) << "swing " << swings;
    EXPECT_NEAR(foot[3], via.yaw, 0.02) << "swing " << swings;
    ++swings;
  }
  EXPECT_EQ(swings, steps.steps.size() - 1);  // the first swing starts in the air
  EXPECT_TRUE(checks(w, steps).passes(R())) << checks(w, steps).to_json(R()).dump(1);
}

TEST(Execution, AWaistLoweredForTheKneesLowersThePendulumWithIt) {
  // The gait's 20-degree knee bend needs no drop on these strides; 40 degrees does.
  robot::Robot bent = R();
  bent.gait.knee_min_deg = 40;
  const wpg::StepsFile steps = straight_walk();
  const Execution w = ExecutionGenerator(bent, {}).generate(steps);
  EXPECT_EQ(ExecutionGenerator(R()).generate(steps).waist_drop, 0.0);
  EXPECT_GT(w.waist_drop, 0.005);
  EXPECT_LE(w.waist_drop, bent.gait.max_waist_drop);
  EXPECT_DOUBLE_EQ(w.cart_height, bent.gait.z_c - w.waist_drop);
  for (const wpg::Sample& s : w.samples) ASSERT_EQ(s.state.waist_z, bent.gait.waist_height - w.waist_drop);
  // The central difference in the general form, at the lowered CoM, agrees with the ZMP column.
  const robot::SelfCollision collision(bent);
  const wpg::MotionReport m = wpg::check_motion(bent, collision, w.samples, steps.first_support, steps.steps);
  EXPECT_TRUE(m.zmp_ok()) << m.zmp.max_error;
  // Every leg keeps its knee bent by 40 degrees at every sample (up to the 1 mm of the search).
  double least_knee = 1e9;
  for (const wpg::Sample& s : w.samples) least_knee = std::min({least_knee, s.q[3], s.q[9]});
  EXPECT_GT(least_knee * 180 / 3.14159265358979323846, 39.5);
}

TEST(Execution, ALandedFootShiftedByACentimetreFailsTheLandingCheck) {
  const wpg::StepsFile steps = straight_walk();
  Execution w = ExecutionGenerator(R()).generate(steps);
  wpg::StepsFile shifted = steps;
  shifted.steps[4].x += 0.01;
  const robot::SelfCollision collision(R());
  EXPECT_FALSE(wpg::check_motion(R(), collision, w.samples, shifted.first_support, shifted.steps).landing.ok());
}

TEST(Execution, StartsAndEndsInTheViaPointPostureOfTheHalfStepWalk) {
  const wpg::StepsFile steps = straight_walk(0.2);
  const Execution w = ExecutionGenerator(R()).generate(steps);
  const wpg::State& first = w.samples.front().state;
  const wpg::State& last = w.samples.back().state;
  const int left = static_cast<int>(Side::left), right = static_cast<int>(Side::right);
  EXPECT_EQ(first.foot[left], Eigen::Vector4d(0, 0, 0, 0));
  EXPECT_EQ(first.foot[right], Eigen::Vector4d(0, -R().gait.via_y, R().gait.via_z, 0));
  EXPECT_EQ(first.com, Eigen::Vector2d(0, 0));
  // Ten steps of 0.2 m: the left foot (the last support) at x = 2.0, the right raised beside it.
  EXPECT_NEAR(last.foot[left][0], 2.0, 1e-12);
  EXPECT_NEAR(last.foot[right][0], 2.0, 1e-12);
  EXPECT_NEAR(last.foot[right][2], R().gait.via_z, 1e-12);
  EXPECT_NEAR((last.com - last.foot[left].head<2>()).norm(), 0, 1e-9);
  EXPECT_NEAR(last.com_acceleration.norm(), 0, 1e-9);
}

TEST(Execution, TurningAndSideStepsOfTheModelPassTheChecks) {
  constexpr double deg = 3.14159265358979323846 / 180;
  wpg::StepsFile steps;
  steps.first_support = Side::right;
  const double x[8] = {0.25, 0.30, 0.20, 0.10, 0.0, 0.15, 0.30, 0.0};
  const double yaw[8] = {0, 15, 15, 20, 0, -15, -10, 0};
  for (int i = 0; i < 8; ++i) steps.steps.push_back({x[i], (i % 2 == 0 ? 1 : -1) * (i == 4 ? 0.30 : 0.20), yaw[i] * deg});
  const Execution w = ExecutionGenerator(R()).generate(steps);
  const wpg::MotionReport m = checks(w, steps);
  EXPECT_TRUE(m.passes(R())) << m.to_json(R()).dump(1);
}

// Random walks in the transition domain (x up to 0.35 m, turns up to 30 degrees, swing heights
// among the gait's): the checks of the pendulum, the support polygon, the swing and the landings
// hold on every one (IK, joint limits and self-collision are the transition model's business:
// the box holds steps the model rejects, and the half-steps fail them there too).
TEST(Execution, RandomWalksPassTheDynamicChecks) {
  support::Rng rng(20261225);
  int kinematic_failures = 0, half_step_failures = 0;
  for (int walk = 0; walk < 40; ++walk) {
    wpg::StepsFile steps;
    steps.first_support = walk % 2 == 0 ? Side::left : Side::right;
    steps.steps = wpg::random_steps(rng, steps.first_support, 6);
    steps.swing_heights = wpg::random_swing_heights(rng, R(), 6);
    const Execution w = ExecutionGenerator(R()).generate(steps);
    const wpg::MotionReport m = checks(w, steps);
    EXPECT_TRUE(m.zmp_ok()) << walk << ": " << m.zmp.max_error;
    EXPECT_TRUE(m.support_ok(R())) << walk << ": " << m.min_support_margin << " at " << m.min_support_margin_at << " s, first step " << steps.steps[0].x << ", " << steps.steps[0].y;
    EXPECT_EQ(m.slide.violations, 0u) << walk;
    EXPECT_TRUE(m.landing.ok()) << walk;
    EXPECT_TRUE(m.speed_ok(R())) << walk << ": " << m.max_foot_speed;
    EXPECT_TRUE(m.at_rest()) << walk;
    kinematic_failures += !m.kinematics.feasible();
    const std::vector<wpg::Sample> half =
        wpg::sample(R(), wpg::make_walk(R(), steps.first_support, steps.steps, wpg::BoundarySolve::at_rest, steps.swing_heights),
                    R().gait.sample_dt);
    static const robot::SelfCollision collision(R());
    half_step_failures += !wpg::kinematic_summary(R(), collision, half, false).feasible();
  }
  std::printf("random walks with a kinematic failure: %d of 40 (the half-steps of the same walks: %d)\n",
              kinematic_failures, half_step_failures);
}

}  // namespace
}  // namespace footlab::planners::preview
