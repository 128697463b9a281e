#include <gtest/gtest.h>

#include <algorithm>

#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/transition_model.hpp"

namespace footlab::planners::wpg {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

TEST(Dichotomy, AcceptsTheMaximumAtOnce) {
  int calls = 0;
  const OverlapSearch s = largest_acceptable_overlap(0.8, [&](double) { return ++calls, true; }, 10);
  EXPECT_DOUBLE_EQ(s.delta, 0.8);
  EXPECT_EQ(calls, 1);
}

TEST(Dichotomy, ConvergesToTheThresholdFromBelow) {
  const OverlapSearch s = largest_acceptable_overlap(1.0, [](double d) { return d <= 0.3141; }, 40);
  EXPECT_LE(s.delta, 0.3141);
  EXPECT_NEAR(s.delta, 0.3141, 1e-9);
}

TEST(Dichotomy, AnytimeNeverWorseThanRaw) {
  int calls = 0;
  auto stop = [&] { return calls >= 3; };
  const OverlapSearch s = largest_acceptable_overlap(1.0, [&](double) { return ++calls, false; }, 40, stop);
  EXPECT_DOUBLE_EQ(s.delta, 0.0);
  EXPECT_TRUE(s.interrupted);
  EXPECT_EQ(s.evaluations, 3);
}

TEST(Bounds, DownwardToUpwardIsT_UpwardToDownwardKeepsTheSwingFootUp) {
  const Sequence seq = make_walk(R(), Side::left, {{0.2, -0.19, 0}, {0.2, 0.19, 0}});
  EXPECT_DOUBLE_EQ(overlap_bound(R(), seq, 0), R().gait.T);
  const double b = overlap_bound(R(), seq, 1);
  const double gap_bound = 2 * R().gait.t1 - R().gait.min_shift_gap;  // Fig. 5.7
  EXPECT_GT(b, 0.0);
  EXPECT_LE(b, gap_bound + 1e-12);
  Sequence at = seq, beyond = seq;
  at.set_overlap(1, b);
  beyond.set_overlap(1, std::min(R().gait.T, b + 0.05));
  const double end = seq.duration();
  EXPECT_TRUE(swing_foot_acceptable(R(), at, 0, end));
  // Beyond the bound: either the ZMP shifts come closer than min_shift_gap, or the swing foot
  // moves below h_clear (too fast is not possible here).
  EXPECT_TRUE(b + 0.05 > gap_bound || !swing_foot_acceptable(R(), beyond, 0, end));
  // Far beyond: the foot comes down while still moving.
  Sequence far = seq;
  far.set_overlap(1, 0.95 * R().gait.T);
  EXPECT_FALSE(swing_foot_acceptable(R(), far, 0, end));
}

TEST(Smoothing, ShortensAndStaysFeasible) {
  const robot::SelfCollision collision(R());
  Sequence seq = make_walk(R(), Side::left, {{0.2, -0.19, 0}, {0.2, 0.19, 0}, {0.2, -0.19, 0}});
  const SmoothingResult r = smooth(R(), seq, kinematic_check(R(), collision));
  EXPECT_LT(r.smoothed_duration, 0.75 * r.raw_duration);
  const auto samples = sample(R(), seq, R().gait.sample_dt);
  const KinematicSummary k = kinematic_summary(R(), collision, samples, false);
  EXPECT_TRUE(k.feasible()) << k.reachable << " " << k.min_self_distance << " " << k.min_joint_margin << " overlaps "
                            << seq.overlaps()[0] << " " << seq.overlaps()[1] << " " << seq.overlaps()[2];
  EXPECT_TRUE(ground_contact_acceptable(R(), seq));
  for (double t = 0; t < seq.duration(); t += 0.001) EXPECT_LT(std::min(seq.at(t).foot[0][2], seq.at(t).foot[1][2]), 1e-9) << t;
}

// Ten of the longest straight strides, smoothed: the swing speed peaks between samples, at other
// phases than the smoothing tests (each overlap shifts the later half-steps in time); the walk
// still keeps the bound between every two of its samples (it went 0.035 % over when only the
// sample times were tested).
TEST(Smoothing, TheLongestStridesKeepTheSpeedBoundBetweenSamples) {
  const robot::SelfCollision collision(R());
  std::vector<Placement> steps;
  for (int i = 0; i < 10; ++i) steps.push_back({0.35, i % 2 == 0 ? -0.22 : 0.22, 0});
  Sequence seq = make_walk(R(), Side::left, steps);
  smooth(R(), seq, kinematic_check(R(), collision));
  const MotionReport report = check_motion(R(), collision, sample(R(), seq, R().gait.sample_dt), Side::left, steps);
  EXPECT_LE(report.max_foot_speed, R().gait.max_swing_speed);
  EXPECT_GT(report.max_foot_speed, 0.99 * R().gait.max_swing_speed);  // the bound binds: the test can fail
  EXPECT_TRUE(report.passes(R()));
}

TEST(Smoothing, PredicateRejectingEverythingKeepsTheRawSequence) {
  Sequence seq = make_walk(R(), Side::left, {{0.2, -0.19, 0}, {0.2, 0.19, 0}});
  const SmoothingResult r = smooth(R(), seq, [](const Sequence&, double, double) { return false; });
  EXPECT_DOUBLE_EQ(r.smoothed_duration, r.raw_duration);
}

TEST(Feasibility, FourTermsAndTheirMinimum) {
  const robot::SelfCollision collision(R());
  const Sequence seq = make_walk(R(), Side::left, {{0.15, -0.2, 0}});
  const Feasibility f = evaluate_feasibility(R(), collision, sample(R(), seq, R().gait.sample_dt));
  ASSERT_TRUE(f.reachable);
  EXPECT_DOUBLE_EQ(f.f_sigma, std::min({f.sc_term, f.jl_term, f.zd_term, f.vz_term}));
  EXPECT_GT(f.min_self_distance, 0);
  EXPECT_GT(f.max_zmp_deviation, 0);  // the legs' masses move the multibody ZMP off the reference
  EXPECT_LT(f.max_zmp_deviation, 0.2);
  // Feet overlapping: self-collision makes f negative.
  const Sequence bad = make_walk(R(), Side::left, {{0.0, -0.07, 0}});
  EXPECT_LT(evaluate_feasibility(R(), collision, sample(R(), bad, R().gait.sample_dt)).f_sigma, 0);
}

TEST(Feasibility, MultibodyZmpOfAStandingRobotIsItsCom) {
  Sequence still(std::vector<HalfStep>{HalfStep(R(), HalfStepKind::upward, Side::left, {0, 0, 0}, {0, -0.19, 0})});
  const auto s = sample(R(), still, R().gait.sample_dt, 0, 0.1);  // feet fixed, CoM nearly still
  const auto zmp = multibody_zmp(R(), s);
  robot::BodyFrames frames = robot::body_frames(R(), waist_pose(R(), s[5].state), s[5].q);
  const robot::MassPoints m = robot::mass_points(R(), frames);
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int k = 0; k < robot::kLinks; ++k) com += m.mass[k] * m.position[k], mass += m.mass[k];
  com /= mass;
  EXPECT_NEAR(zmp[5].x(), com.x(), 5e-3);
  EXPECT_NEAR(zmp[5].y(), com.y(), 5e-3);
}

TEST(TransitionModel, SymmetryAndGrid) {
  TransitionGrid g;
  EXPECT_EQ(g.size(), 600u);
  EXPECT_DOUBLE_EQ(g.point(0).x, -0.35);
  EXPECT_NEAR(g.point(599).y, -0.02, 1e-15);
  const robot::SelfCollision collision(R());
  const TransitionVerdict good = evaluate_transition(R(), collision, {0.2, -0.22, 0});
  const TransitionVerdict feet_overlap = evaluate_transition(R(), collision, {0.0, -0.02, 0});
  EXPECT_TRUE(good.kept);
  EXPECT_FALSE(feet_overlap.kept);
  const support::Json m = model_json(R(), g, {good, feet_overlap});
  ASSERT_EQ(m["left"].size(), 1u);
  EXPECT_DOUBLE_EQ(m["right"][0][1].get<double>(), 0.22);
}

}  // namespace
}  // namespace footlab::planners::wpg
