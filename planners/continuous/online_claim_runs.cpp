#include "planners/continuous/online_claim_runs.hpp"

namespace footlab::planners::continuous {

OnlineClaimSetup::OnlineClaimSetup(std::uint64_t seed)
    : model(default_continuous_model()),
      room(scene::read_scene(examples_dir() / "room.json")),
      checkers(model, obstacles_of(room)),
      goals(random_goals(checkers, room, 8, seed)),
      raw(raw_step_robot(robot::default_robot(), model)),
      self(raw),
      boxes(raw, room),
      check(body_check(raw, self, boxes)) {}

std::size_t online_claim_goals(const support::ClaimContext& ctx) { return ctx.quick() ? 2 : 8; }
double online_claim_playback_speed(const support::ClaimContext& ctx) { return ctx.quick() ? 20 : 4; }

std::unique_ptr<OnlineClaimSetup> online_claim_setup(const support::ClaimContext& ctx) {
  seed_ompl(ctx.seed);
  return std::make_unique<OnlineClaimSetup>(ctx.seed);
}

PhaseOneResult online_claim_path(const OnlineClaimSetup& setup, std::size_t g) {
  PhaseOneOptions p1;
  p1.time_limit = 10;
  p1.simplify = true;
  return plan_phase_one(setup.checkers.planning, setup.goals[g].start_config, setup.goals[g].goal, p1);
}

std::optional<OnlineResult> online_claim_goal(const OnlineClaimSetup& setup, std::size_t g, double playback_speed) {
  const RoomGoal& goal = setup.goals[g];
  const PhaseOneResult path = online_claim_path(setup, g);
  if (!path.found) return std::nullopt;
  OnlineOptions opt;
  opt.playback_speed = playback_speed;
  return run_online(setup.raw, setup.checkers.construction, PathFunction(setup.model, path.path), goal.goal, goal.start,
                    setup.check, opt, setup.checkers.steps_beyond_phi());
}

}  // namespace footlab::planners::continuous
