// The self-collision pruning is exact only if its lower bound never exceeds the FCL distance.
#include <gtest/gtest.h>

#include <algorithm>

#include "planners/robot/body.hpp"
#include "support/rng.hpp"

namespace footlab::planners::robot {
namespace {

TEST(SelfCollision, LowerBoundNeverExceedsTheDistanceAndPruningKeepsTheMinimum) {
  const Robot& r = default_robot();
  const SelfCollision sc(r);
  support::Rng rng(7);
  int tight = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const Pose waist = yaw_pose(0, 0, r.gait.waist_height, rng.uniform(-0.5, 0.5));
    JointVector q{};
    for (int j = 0; j < kJoints; ++j) q[j] = rng.uniform(r.limits.lower[j], r.limits.upper[j]);
    const BodyFrames frames = body_frames(r, waist, q);
    double brute = 1e9;
    for (const auto& [a, b] : sc.pairs()) {
      const double d = sc.pair_distance(frames, a, b);
      brute = std::min(brute, d);
      const double lower = sc.distance_lower_bound(frames, a, b);
      EXPECT_LE(lower, std::max(d, 0.0) + 1e-6) << "links " << a << ", " << b;
      if (d > 0.01 && lower > 0.9 * d) ++tight;
    }
    EXPECT_EQ(sc.min_distance(frames), brute);
  }
  EXPECT_GT(tight, 0);  // the separating axes do better than a vacuous bound
}

}  // namespace
}  // namespace footlab::planners::robot
