// The direct C_z of §5.1.2: the pruned evaluation is the exact minimum, the FCL baselines agree,
// every sampled body point lies in the swept volume with its margin, and the right-support
// transitions are the mirror images of the left ones.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "planners/discrete/swept_baselines.hpp"
#include "planners/discrete/swept_direct.hpp"
#include "planners/robot/body.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/sequence.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::planners::discrete {
namespace {

constexpr double kDeg = std::numbers::pi / 180;
const wpg::Placement kStep{0.15, -0.21, 10 * kDeg};  // a forward step with a turn

Eigen::Vector3d random_point(support::Rng& rng, const std::array<Eigen::Vector3d, 2>& box, double grow) {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) p[k] = rng.uniform(box[0][k] - grow, box[1][k] + grow);
  return p;
}

TEST(SweptDirect, PrunedEvaluationIsTheExactMinimum) {
  const SweptDistance C(robot::default_robot(), kStep);
  support::Rng rng(7);
  const auto box = C.sweep().bounds();
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector3d p = random_point(rng, box, 0.1);
    EXPECT_EQ(C(p), C.brute_force(p)) << p.transpose();
  }
}

// within_margin prunes with a tree of padded boxes over the runs of bodies: it must still give
// the sign of the exact minimum, also for points on the margin's boundary of a shin or a foot
// (up to 1e-9 m, where a box that were not padded, or a wrong bound, would drop a body), and
// with a margin of 0 (points on the bodies' surfaces).
TEST(SweptDirect, TheSignTestIsTheSignOfTheExactMinimum) {
  support::Rng rng(9);
  for (const double margin : {kThesisMargin, 0.0}) {
    const SweptDistance C(robot::default_robot(), kStep, margin);
    const auto box = C.sweep().bounds();
    int inside = 0, near = 0;
    for (int i = 0; i < 4000; ++i) {
      Eigen::Vector3d p = random_point(rng, box, 0.1);
      const double gap = C.margin() + rng.uniform(-1e-9, 1e-9);
      if (i % 4 == 0) {  // on the margin's boundary of a shin
        const auto& c = C.sweep().shins[rng.below(C.sweep().shins.size())];
        const Eigen::Vector3d axis = c.b - c.a, radial = axis.unitOrthogonal();
        p = c.a + rng.uniform(0, 1) * axis + (c.radius + gap) * radial;
        ++near;
      } else if (i % 4 == 1) {  // on the margin's boundary of a face of a foot
        const auto& b = C.sweep().feet[rng.below(C.sweep().feet.size())];
        Eigen::Vector3d local;
        for (int k = 0; k < 3; ++k) local[k] = rng.uniform(-b.half[k], b.half[k]);
        const int axis = static_cast<int>(rng.below(3));
        local[axis] = (rng.below(2) ? 1 : -1) * (b.half[axis] + gap);
        p = b.centre + b.R * local;
        ++near;
      }
      const bool in = C.brute_force(p) <= 0;
      inside += in;
      EXPECT_EQ(C.within_margin(p), in) << p.transpose() << " margin " << margin;
      EXPECT_EQ(C.within_margin(p), C(p) <= 0) << p.transpose() << " margin " << margin;
    }
    EXPECT_GT(inside, 0);
    EXPECT_LT(inside, 4000 - near);
  }
}

TEST(SweptDirect, FclBaselinesGiveTheSameDistanceOutsideAndTheSameSign) {
  const SweptDistance C(robot::default_robot(), kStep);
  const ThesisDirectDistance thesis(C.sweep());
  const BroadphaseDirectDistance broadphase(C.sweep());
  support::Rng rng(8);
  const auto box = C.sweep().bounds();
  int inside = 0;
  for (int i = 0; i < 400; ++i) {
    const Eigen::Vector3d p = random_point(rng, box, 0.05);
    const double ours = C(p), a = thesis(p), b = broadphase(p);
    EXPECT_EQ(ours <= 0, a <= 0) << p.transpose();
    EXPECT_EQ(ours <= 0, b <= 0) << p.transpose();
    if (ours + C.margin() > 1e-6) {  // outside every body: the same distance
      EXPECT_NEAR(ours, a, 1e-6);
      EXPECT_NEAR(ours, b, 1e-6);
    } else {
      ++inside;
    }
  }
  EXPECT_GT(inside, 0);  // the check covered points inside the legs too
}

// Points of the bodies computed independently of the sweep: the frames of every sample of the
// walk, and points inside the shin capsules and foot boxes, and points pushed out of the bodies
// by less than the margin.
TEST(SweptDirect, ContainsEverySampledBodyPointWithItsMargin) {
  const robot::Robot& r = robot::default_robot();
  const SweptDistance C(r, kStep);
  const std::vector<wpg::Sample> samples = wpg::sample(r, wpg::make_walk(r, Side::left, {kStep}), r.gait.sample_dt);
  const auto frames = wpg::body_frames(r, samples);
  ASSERT_EQ(C.sweep().samples, samples.size());
  support::Rng rng(9);
  const double m = C.margin();
  for (const robot::BodyFrames& f : frames) {
    for (int link : {robot::right_shin, robot::left_shin}) {
      const robot::Pose& P = f.link[link];
      const double along = rng.uniform(r.shin_capsule.from, r.shin_capsule.to);
      const double angle = rng.uniform(0, 2 * std::numbers::pi);
      for (double radial : {0.0, rng.uniform(0, r.shin_capsule.radius), r.shin_capsule.radius + 0.9 * m}) {
        const Eigen::Vector3d p = P.apply({radial * std::cos(angle), radial * std::sin(angle), -along});
        EXPECT_LT(C(p), 1e-12) << robot::link_name(link) << " radial " << radial;
      }
    }
    for (int link : {robot::right_foot, robot::left_foot}) {
      const robot::Pose& P = f.link[link];
      const Eigen::Vector3d half = r.foot_box.size / 2;
      Eigen::Vector3d local;
      for (int k = 0; k < 3; ++k) local[k] = rng.uniform(-half[k], half[k]);
      EXPECT_LT(C(P.apply(r.foot_box.centre + local)), 1e-12);
      const Eigen::Vector3d beyond_sole = r.foot_box.centre + Eigen::Vector3d(local.x(), local.y(), -half.z() - 0.9 * m);
      EXPECT_LT(C(P.apply(beyond_sole)), 0) << robot::link_name(link);
    }
  }
  // And a point beyond the margin of the whole sweep is outside.
  const auto box = C.sweep().bounds();
  EXPECT_GT(C(Eigen::Vector3d(box[1].x() + 2 * m, 0, 0.1)), 0);
}

TEST(SweptDirect, RightSupportIsTheMirrorImage) {
  const robot::Robot& r = robot::default_robot();
  const SweptDistance left(r, kStep);
  // Built from the right-support walk itself, not from the left one.
  const SweptDistance right(sweep_lower_legs(r, {kStep.x, -kStep.y, -kStep.yaw}, Side::right));
  support::Rng rng(10);
  const auto box = right.sweep().bounds(), left_box = left.sweep().bounds();
  EXPECT_NEAR(box[0].y(), -left_box[1].y(), 1e-9);
  EXPECT_NEAR(box[1].y(), -left_box[0].y(), 1e-9);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p = random_point(rng, box, 0.05);
    EXPECT_NEAR(right(p), left.value(p, Side::right), 1e-9) << p.transpose();
    EXPECT_NEAR(right(p), left(mirror(p)), 1e-9);
  }
}

TEST(SweptDirect, UnreachableTransitionIsAnInputError) {
  EXPECT_THROW(SweptDistance(robot::default_robot(), {1.5, -0.2, 0}, kThesisMargin, 0, "model: left[3]"), InputError);
}

}  // namespace
}  // namespace footlab::planners::discrete
