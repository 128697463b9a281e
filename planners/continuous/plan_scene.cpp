#include "planners/continuous/plan_scene.hpp"

#include <cmath>

#include "planners/continuous/motion.hpp"
#include "planners/scene/box_collision.hpp"
#include "support/error.hpp"

namespace footlab::planners::continuous {

void check_scene_plan_request(const ScenePlanRequest& o) {
  const PhaseOneOptions& p = o.phase_one;
  if (!is_planner_name(p.planner)) throw InputError("--planner", "unknown planner '" + p.planner + "'");
  if (!(p.time_limit > 0)) throw InputError("--time-limit", "must be positive");
  if (!(p.resolution > 0 && p.resolution < 1)) throw InputError("--resolution", "must lie in (0, 1)");
  if (o.range_given && !(p.range > 0 && std::isfinite(p.range))) throw InputError("--range", "must be a positive length (m)");
  if (!(o.playback_speed > 0)) throw InputError("--playback-speed", "must be positive");
}

ScenePlanAnswer plan_scene(const ScenePlanRequest& o) {
  check_scene_plan_request(o);
  seed_ompl(o.seed);
  ContinuousOptions options;
  options.seed = o.seed;
  options.phase_one = o.phase_one;
  options.beyond_phi = !o.phi_steps_only;
  options.online = o.motion;
  options.online_options.smooth = o.smooth;
  options.online_options.playback_speed = o.playback_speed;
  options.online_options.realtime = o.realtime;
  ScenePlanAnswer answer;
  answer.raw = raw_step_robot(*o.robot, *o.model);
  const robot::SelfCollision self(answer.raw);
  const scene::RobotBoxCollision boxes(answer.raw, *o.scene);
  const wpg::TrajectoryCheck check = body_check(answer.raw, self, boxes);
  const Checkers checkers(*o.model, obstacles_of(*o.scene), *o.robot);
  answer.result = plan_continuous(checkers, *o.scene, options, &answer.raw, &check);
  answer.doc = continuous_plan_json(answer.result, *o.model);
  if (o.motion && answer.result.online && answer.result.online->motion.size() > 0)
    answer.samples = wpg::sample(answer.raw, answer.result.online->motion, answer.raw.gait.sample_dt);
  return answer;
}

}  // namespace footlab::planners::continuous
