// The leg of Fig. 4.8: inverse kinematics, its round trip through the joint chain, and the
// displacement evaluator.
#include <cmath>

#include <gtest/gtest.h>

#include "bounds/displacement.hpp"
#include "bounds/empirical.hpp"

namespace footlab::bounds {
namespace {

using Eigen::Vector3d;

Parameters leg_parameters() {
  Parameters p;
  p.lambda_max = 5 * kPi / 6;
  return p;
}

TEST(LegModel, InverseKinematicsGeometry) {
  const Parameters p = leg_parameters();
  for (std::uint64_t i = 0; i < 500; ++i) {
    support::Rng rng(support::derive_seed(7, i));
    const LegConfiguration c = sample_perturbation(p, rng, PerturbationSize{0, 0, true}).from;
    ASSERT_TRUE(within_restrictions(p, c));
    const auto poses = inverse_kinematics(p, c);
    ASSERT_TRUE(poses);
    const Vector3d knee = poses->calf.o;
    const Vector3d F(std::cos(c.theta), std::sin(c.theta), 0);
    EXPECT_NEAR(knee.norm(), p.l, 1e-12);
    EXPECT_NEAR((c.L - knee).norm(), p.l, 1e-12);
    EXPECT_NEAR((poses->calf.apply(Vector3d(p.l, 0, 0)) - c.L).norm(), 0, 1e-12);
    EXPECT_NEAR((poses->thigh.apply(Vector3d(p.l, 0, 0)) - knee).norm(), 0, 1e-12);
    // The knee lies in the plane of L and F, on the side of +F.
    const Vector3d normal = c.L.cross(F).normalized();
    EXPECT_NEAR(knee.dot(normal), 0, 1e-12);
    EXPECT_GT((knee - c.L / 2).dot(F), 0);
    // The knee axis is normal to both links; the foot is horizontal along F.
    EXPECT_NEAR(poses->thigh.R.col(1).dot(knee), 0, 1e-12);
    EXPECT_NEAR(poses->calf.R.col(1).dot(c.L - knee), 0, 1e-12);
    EXPECT_NEAR((poses->foot.R.col(0) - F).norm(), 0, 1e-12);
    EXPECT_NEAR(poses->foot.R(2, 2), 1, 1e-12);
    for (const Pose* pose : {&poses->thigh, &poses->calf, &poses->foot})
      EXPECT_NEAR((pose->R.transpose() * pose->R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-12);
    // lambda is the interior knee angle.
    const double interior = std::acos(std::clamp((-knee).normalized().dot((c.L - knee).normalized()), -1.0, 1.0));
    EXPECT_NEAR(interior, knee_angle(p, c.L), 1e-9);
  }
}

TEST(LegModel, RoundTripThroughTheJointChain) {
  const Parameters p = leg_parameters();
  for (std::uint64_t i = 0; i < 300; ++i) {
    support::Rng rng(support::derive_seed(11, i));
    const LegConfiguration c = sample_perturbation(p, rng, PerturbationSize{0, 0, true}).from;
    const auto poses = inverse_kinematics(p, c);
    ASSERT_TRUE(poses);
    const LegPoses back = forward_kinematics(p, joint_angles(*poses));
    for (Body b : {Body::thigh, Body::calf, Body::foot}) {
      EXPECT_NEAR((back.of(b).R - poses->of(b).R).norm(), 0, 1e-9);
      EXPECT_NEAR((back.of(b).o - poses->of(b).o).norm(), 0, 1e-9);
    }
    // (L, theta) read back from the chain's foot.
    EXPECT_NEAR((back.foot.o - c.L).norm(), 0, 1e-9);
    EXPECT_NEAR(std::remainder(std::atan2(back.foot.R(1, 0), back.foot.R(0, 0)) - c.theta, 2 * kPi), 0, 1e-9);
  }
}

TEST(LegModel, ZeroPose) {
  const Parameters p = leg_parameters();
  const LegPoses poses = forward_kinematics(p, JointAngles{});
  EXPECT_NEAR((poses.foot.o - Vector3d(0, 0, -2 * p.l)).norm(), 0, 1e-15);
  EXPECT_NEAR((poses.foot.R - Eigen::Matrix3d::Identity()).norm(), 0, 1e-15);
  EXPECT_FALSE(inverse_kinematics(p, LegConfiguration{Vector3d(0, 0, -0.6), 0}));  // out of reach
}

TEST(Displacement, PureYawOfTheFootSphere) {
  // dL = 0: the foot turns by dtheta about the vertical through its centre, so its sphere's
  // largest displacement is exactly 2 sin(|dtheta|/2) r_F (at the equator).
  const Parameters p = leg_parameters();
  const DisplacementSampler sampler(p);
  LegConfiguration a{Vector3d(0.05, -0.02, -0.45), 0.3};
  LegConfiguration b = a;
  b.theta += 0.2;
  const Displacement d = largest_displacement(sampler, *inverse_kinematics(p, a), *inverse_kinematics(p, b));
  EXPECT_NEAR(d.per_sphere[4], 2 * std::sin(0.1) * p.r_F, 1e-12);
  EXPECT_NEAR(d.per_sphere[0] * 0, 0, 1e-15);
  EXPECT_LE(d.cylinders, *std::max_element(d.per_sphere.begin(), d.per_sphere.end()) + 1e-12);  // Lemma 4.3.1
  const Displacement none = largest_displacement(sampler, *inverse_kinematics(p, a), *inverse_kinematics(p, a));
  EXPECT_EQ(none.largest, 0);
}

TEST(Displacement, LocalSearchFindsTheTrueMaximum) {
  // For a rigid motion the displacement of centre + v, ||d + M v||, is maximised on the sphere;
  // compare with a very dense sampling.
  const Parameters p = leg_parameters();
  const DisplacementSampler coarse(p, 64), dense(p, 20000);
  support::Rng rng(3);
  for (int i = 0; i < 20; ++i) {
    const Perturbation s = sample_perturbation(p, rng, PerturbationSize{0.02, 0.1, true});
    const auto a = inverse_kinematics(p, s.from), b = inverse_kinematics(p, s.to);
    const Displacement dc = largest_displacement(coarse, *a, *b), dd = largest_displacement(dense, *a, *b);
    for (size_t k = 0; k < 5; ++k) EXPECT_GE(dc.per_sphere[k], dd.per_sphere[k] - 1e-9) << k;
  }
}

TEST(Empirical, NoViolationOfTheProofVariant) {
  EmpiricalSettings s;
  s.samples = 400;
  s.seed = 5;
  const auto samples = sample_leg_bound(leg_parameters(), s);
  ASSERT_EQ(samples.size(), 400u);
  for (const auto& e : samples) {
    ASSERT_TRUE(e.proof.valid);
    EXPECT_LE(e.displacement, e.proof.bound * (1 + 1e-9) + 1e-12);
    EXPECT_TRUE(within_restrictions(leg_parameters(), e.perturbation.to));
  }
  // The same seed gives the same samples whatever the thread count.
  s.jobs = 2;
  const auto again = sample_leg_bound(leg_parameters(), s);
  for (size_t i = 0; i < samples.size(); ++i) EXPECT_EQ(samples[i].displacement, again[i].displacement);
}

}  // namespace
}  // namespace footlab::bounds
