#pragma once
// The runs of claim ch6-online (claim_online.cpp), for the claim and for walk-in-simulation, which
// plays their motions in the rigid-body simulation: the room, its random goals, the raw-step
// robot and the smoothing's checks, and per goal phase 1's path and the online phases 2 and 3.
#include <memory>
#include <optional>

#include "planners/continuous/motion.hpp"
#include "planners/continuous/online.hpp"
#include "planners/continuous/pipeline.hpp"
#include "planners/continuous/room_goals.hpp"
#include "support/claim.hpp"

namespace footlab::planners::continuous {

struct OnlineClaimSetup {
  const ContinuousModel& model;
  const scene::Scene room;
  const Checkers checkers;
  const std::vector<RoomGoal> goals;
  const robot::Robot raw;  // the raw-step robot
  const robot::SelfCollision self;
  const scene::RobotBoxCollision boxes;
  const wpg::TrajectoryCheck check;
  explicit OnlineClaimSetup(std::uint64_t seed);
};

std::size_t online_claim_goals(const support::ClaimContext& ctx);    // goals run (of the 8 drawn)
double online_claim_playback_speed(const support::ClaimContext& ctx);  // the executor's speed-up

// Seeds OMPL with ctx.seed and draws the room's goals: the goals' paths are then those of the
// claim when the goals are planned in order.
std::unique_ptr<OnlineClaimSetup> online_claim_setup(const support::ClaimContext& ctx);

// Goal g's phase 1 (RRT-Connect, 10 s, simplified): the only part that draws from OMPL's seeded
// generator, so a goal skipped needs only this for the next goals to get the claim's paths.
PhaseOneResult online_claim_path(const OnlineClaimSetup& setup, std::size_t g);
// Goal g: its phase 1, then the online builder and executor; none when phase 1 finds no path.
// The motion (OnlineResult::motion) is in the room's frame.
std::optional<OnlineResult> online_claim_goal(const OnlineClaimSetup& setup, std::size_t g, double playback_speed);

}  // namespace footlab::planners::continuous
