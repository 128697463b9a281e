#pragma once
// The motion of a plan (§5.3.2): its raw walk of half-steps (wpg::make_walk, in the frame of the
// start's support foot), and its smoothing by the homotopy of §4.2.2, overlap by overlap in
// order, each overlap's dichotomy checking along the smoothed motion the real robot bodies (the
// FCL shapes of the robot file) against the boxes, the soles on the floor against the holes,
// and the kinematic constraints (joint limits, self-collision) - no swept volumes there, as the
// thesis says. Anytime: a time budget ends the smoothing with the overlaps set so far, never
// worse than the raw plan (an overlap that is not accepted stays 0).
#include <filesystem>
#include <optional>
#include <vector>

#include "planners/discrete/transition_model.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/scene/plan.hpp"
#include "planners/wpg/smoothing.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::planners::discrete {

using robot::Side;

// The scene a plan's motion must clear: every box grown by the planners' margin (kThesisMargin,
// 1 cm, §5.1.2) on every side, as the exact check of the steps (step_verifier.hpp) grows them. A
// body moves at most about 1 cm between two 5 ms samples (the 2 m/s swing-speed bound), so a
// motion clear of these boxes at its samples does not touch the boxes between them.
scene::Scene clearance_scene(const scene::Scene& scene);

// The steps of a plan as a STEPS.json (yaw in radians; swing heights when the plan has them).
wpg::StepsFile steps_file(const robot::Robot& robot, const scene::Plan& plan);
wpg::Sequence plan_walk(const robot::Robot& robot, const scene::Plan& plan);

// The robot's bodies against the scene on [t_begin, t_end] of a walk started on `start`
// (sampled on the global grid of the gait's sample_dt, as wpg::kinematic_check): no link meets a
// box, and every foot on the floor (height below 1 mm) has its sole free of the holes and inside
// the bounds.
// With `self`, also the kinematic check (wpg::kinematic_check) on the same samples, in one pass:
// motion_free(..., nullptr) && wpg::kinematic_check(robot, *self)(seq, t_begin, t_end), each
// sample's IK and body frames computed once.
bool motion_free(const robot::Robot& robot, const scene::Scene& scene, const scene::RobotBoxCollision& boxes,
                 const wpg::Sequence& seq, double t_begin, double t_end, const robot::SelfCollision* self = nullptr);
// The same for a walk that starts on `start` instead of the scene's start (one transition's walk).
bool walk_free(const robot::Robot& robot, const scene::Scene& scene, const scene::RobotBoxCollision& boxes,
               const wpg::Sequence& seq, const scene::Footprint& start, double t_begin, double t_end,
               const robot::SelfCollision* self = nullptr);
// The same test on samples of any generator (the preview execution's among them), in order:
// the time of the first sample that fails it (bodies against the boxes, soles against the holes
// and bounds, and with `self` IK, joint limits and self-collision), or none. The samples are in the
// frame of a walk that starts on the scene's start, or on `start`.
std::optional<double> first_collision(const robot::Robot& robot, const scene::Scene& scene,
                                      const scene::RobotBoxCollision& boxes, const std::vector<wpg::Sample>& samples,
                                      const robot::SelfCollision* self = nullptr);
std::optional<double> first_collision(const robot::Robot& robot, const scene::Scene& scene,
                                      const scene::RobotBoxCollision& boxes, const std::vector<wpg::Sample>& samples,
                                      const robot::SelfCollision* self, const scene::Footprint& start);

// Lowers each swing of a found plan (after the first, which leaves the start posture) to the
// lowest via-point height of the model at which both transitions it spans are still transitions
// of the model and pass the exact check of the planners (step_verifier.hpp: the robot's real bodies
// 1 cm, kThesisMargin, clear of the boxes along their raw motion, no swept volumes), one swing
// after the other from the start. The planner draws heights at random; this keeps a high swing only where it
// steps over something. Returns the number of swings lowered.
std::size_t lower_swings(const robot::Robot& robot, const scene::Scene& scene, const TransitionModel& model,
                         scene::Plan& plan);

struct PlanSmoothing {
  wpg::SmoothingResult result;
  double smoothing_time_s = 0;   // wall-clock time of the smoothing
  double raw_duration_s = 0, smoothed_duration_s = 0;  // execution times of the motions
  bool interrupted = false;      // the budget ended it
  std::size_t overlaps_set = 0;  // overlaps accepted > 0
};

// Smooths `seq` (the walk of a plan from `scene.start`) in place.
PlanSmoothing smooth_plan(const robot::Robot& robot, const scene::Scene& scene, wpg::Sequence& seq,
                          double time_budget_s = 1e9);

// Writes TRAJ.csv and TRAJ.json beside it (the files of `footlab wpg sequence`), in the scene's
// frame: the first sample's support foot on the start, footprints[0] of the plan (TRAJ.json
// also records the start's pose).
void write_motion(const std::filesystem::path& csv, const robot::Robot& robot, const scene::Plan& plan,
                  const scene::Scene& scene, const wpg::Sequence& seq, bool smoothed);
// The same for samples of any generator, with `doc` (the generator's TRAJ.json) completed by the
// file, the frame and the start (in_scene_frame).
void write_motion(const std::filesystem::path& csv, const robot::Robot& robot, const scene::Scene& scene,
                  const std::vector<wpg::Sample>& samples, support::Json doc);

// The pose of a plan's walk's frame (the start's support foot) in the scene's frame.
wpg::Placement walk_frame(const scene::Scene& scene);
// `doc` (a generator's TRAJ.json) with the frame its samples are written in (the scene's) and the
// start's pose: TRAJ.json of write_motion without its "csv".
support::Json in_scene_frame(support::Json doc, const scene::Scene& scene);

}  // namespace footlab::planners::discrete
