// RobotBoxCollision::Sweep (the (link, box) lower bounds carried from sample to sample) against
// RobotBoxCollision::collides at every sample of random walks among random boxes placed on the
// robot's way: the same answer everywhere, colliding or not, a sweep going on after a collision.
#include <gtest/gtest.h>

#include <numbers>

#include "planners/scene/box_collision.hpp"
#include "planners/wpg/random_walk.hpp"
#include "planners/wpg/sampling.hpp"

namespace footlab::planners::scene {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

TEST(BoxSweep, EqualsThePerSampleTestAtEverySample) {
  support::Rng rng(5);
  std::size_t colliding = 0, free = 0, changes = 0;
  for (int trial = 0; trial < 20; ++trial) {
    wpg::Sequence seq = wpg::make_walk(R(), robot::Side::left, wpg::random_steps(rng, robot::Side::left, 4));
    wpg::randomise_overlaps(rng, seq);
    const std::vector<wpg::Sample> samples = wpg::sample(R(), seq, R().gait.sample_dt);
    // Boxes near the feet and the knees at random samples: small and large, low and high, turned.
    Scene scene;
    for (int b = 0; b < 4; ++b) {
      const wpg::Sample& at = samples[rng.below(samples.size())];
      const Eigen::Vector4d& foot = at.state.foot[rng.below(2)];
      Box box;
      box.size = {rng.uniform(0.02, 0.6), rng.uniform(0.02, 0.6), rng.uniform(0.02, 0.5)};
      box.centre = {foot.x() + rng.uniform(-0.25, 0.25), foot.y() + rng.uniform(-0.25, 0.25),
                    rng.uniform(0.0, 0.5)};
      box.yaw_deg = rng.uniform(-180, 180);
      scene.boxes.push_back(box);
    }
    const RobotBoxCollision boxes(R(), scene);
    RobotBoxCollision::Sweep sweep(R(), boxes);
    bool previous = false;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const robot::BodyFrames f = robot::body_frames(R(), wpg::waist_pose(R(), samples[i].state), samples[i].q);
      const bool expected = boxes.collides(f);
      ASSERT_EQ(sweep.collides(f), expected) << "trial " << trial << ", sample " << i;
      (expected ? colliding : free) += 1;
      changes += i > 0 && expected != previous;
      previous = expected;
    }
  }
  // The comparison saw both answers, and the motion entering and leaving the boxes.
  EXPECT_GT(colliding, 100u);
  EXPECT_GT(free, 100u);
  EXPECT_GT(changes, 10u);
}

}  // namespace
}  // namespace footlab::planners::scene
