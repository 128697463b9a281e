// The planners' A* on an empty floor (planners/discrete/free_floor.hpp), the planners' side of
// claim hrp2-as-2cm: plans end in their goal disk, unreachable disks within the budget are
// reported as not found, and the answers do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "planners/discrete/free_floor.hpp"
#include "planners/discrete/swept_volume.hpp"

namespace footlab::planners::discrete {
namespace {

TEST(FreeFloor, PlansEndInTheirDiskAndDoNotDependOnThreads) {
  const robot::Robot& robot = robot::default_robot();
  const TransitionModel model{default_transition_model(robot, 2), robot.gait.via_z};
  const std::vector<FreeFloorGoal> goals{{0.6, -0.3, 0.05}, {-0.4, 0.5, 0.05}, {1.2, 0.9, 0.03}};
  const std::vector<FreeFloorPlan> one = plan_on_free_floor(robot, model, goals, 20'000, 120, 1);
  ASSERT_EQ(one.size(), goals.size());
  for (std::size_t i = 0; i < goals.size(); ++i) {
    ASSERT_TRUE(one[i].found) << i;
    EXPECT_GE(one[i].steps, 1u);
    EXPECT_LE(std::hypot(one[i].end_x - goals[i].x, one[i].end_y - goals[i].y), goals[i].radius + 1e-9) << i;
  }
  const std::vector<FreeFloorPlan> two = plan_on_free_floor(robot, model, goals, 20'000, 120, 2);
  for (std::size_t i = 0; i < goals.size(); ++i) {
    EXPECT_EQ(two[i].steps, one[i].steps);
    EXPECT_EQ(two[i].end_x, one[i].end_x);
  }
  // Ten expansions cannot walk 1.5 m: not found, and said so.
  const std::vector<FreeFloorPlan> short_budget = plan_on_free_floor(robot, model, {{1.5, 0, 0.01}}, 10, 120, 1);
  EXPECT_FALSE(short_budget[0].found);
  EXPECT_NE(short_budget[0].status, Status::exact_solution);
}

}  // namespace
}  // namespace footlab::planners::discrete
