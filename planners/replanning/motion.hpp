#pragma once
// The motion the executor plays (§5.4): a plan's steps as half-steps of the walking pattern
// generator (wpg::make_walk, in the frame of the scenario's start), closed by a downward
// half-step that sets the swing foot down beside the support foot, so that every motion - the
// one reaching the goal as the one stopped short - ends at rest in double support.
//
// Half-step 2k is the landing of step k, 2k + 1 the lift-off after it, 2n the closing one. By
// the independence of half-steps (§4.2.2, §5.4), a motion whose first d half-steps and first
// d - 1 overlaps are those of another one has the same trajectory before
// min(old.start(d), new.start(d)): the splice time.
#include <vector>

#include "planners/scene/plan.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::replanning {

using robot::Side;

struct Motion {
  scene::Footprint start;                 // the scenario's start: the origin of the walk frame
  std::vector<scene::Step> steps;         // transitions of the model (STEPS.json steps)
  std::vector<scene::Footprint> footprints;  // world, steps.size() + 1 (footprints[0]: start)
  wpg::Sequence seq;                      // 2 steps.size() + 1 half-steps
  std::size_t searched_overlaps = 0;      // overlaps 0 .. searched-1 went through a smoothing search
  bool improvement_tried = false;         // the idle planner tried to shorten these steps

  std::size_t landing(std::size_t step) const { return 2 * step; }  // its half-step
  double duration() const { return seq.duration(); }
  // The step executing at t: the one whose landing and lift-off half-steps contain t (the
  // closing half-step counts as step steps.size()).
  std::size_t step_at(double t) const;
};

// The raw motion (every overlap 0) of `steps` from `start`.
Motion raw_motion(const robot::Robot& robot, const scene::Footprint& start, std::vector<scene::Step> steps);
// `old` with its steps from `keep` on replaced by `tail`: the half-steps and overlaps of the
// first `keep` steps kept (overlaps 0 .. 2 keep - 2), every later overlap 0 (unsmoothed).
Motion replace_steps(const robot::Robot& robot, const Motion& old, std::size_t keep, std::vector<scene::Step> tail);
// Where `next`, made from `old` by replace_steps(keep) or by changing overlap 2 keep - 1 and
// later ones, starts to differ from it: min(old.start(2 keep), next.start(2 keep)).
double splice_time(const Motion& old, const Motion& next, std::size_t first_changed_half_step);

// The executed sample at t (the global 5 ms grid: t = i dt): state and joint angles (IK).
wpg::Sample sample_at(const robot::Robot& robot, const Motion& motion, double t);

// As a PLAN.json (found when the last footprint reaches `goal`).
scene::Plan to_plan(const Motion& motion, const scene::Goal& goal);

}  // namespace footlab::planners::replanning
