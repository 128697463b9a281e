#include "planners/replanning/motion.hpp"

#include <algorithm>
#include <numbers>

#include "support/error.hpp"

namespace footlab::planners::replanning {

std::size_t Motion::step_at(double t) const {
  std::size_t k = 0;
  while (k < steps.size() && t >= seq.start(landing(k + 1))) ++k;
  return k;
}

Motion raw_motion(const robot::Robot& robot, const scene::Footprint& start, std::vector<scene::Step> steps) {
  Motion m;
  m.start = start;
  m.footprints = scene::footprints_of(start, steps);
  std::vector<wpg::HalfStep> h;
  Side support = start.foot;
  wpg::Placement support_pose{0, 0, 0};
  if (!steps.empty()) {
    std::vector<wpg::Placement> placements;
    for (const scene::Step& s : steps) placements.push_back({s.x, s.y, s.theta_deg * std::numbers::pi / 180});
    const wpg::Sequence walk = wpg::make_walk(robot, start.foot, placements);
    for (std::size_t k = 0; k < walk.size(); ++k) h.push_back(walk.half_step(k));
    support = h.back().support();
    support_pose = h.back().support_pose();
  }
  // Closing: the swing foot straight down from the via point (0, SF_y(T), SF_z(T)) of the support.
  const wpg::Placement beside{0, robot::lateral_sign(robot::other(support)) * robot.gait.via_y, 0};
  h.emplace_back(robot, wpg::HalfStepKind::downward, support, support_pose, beside);
  m.steps = std::move(steps);
  m.seq = wpg::Sequence(std::move(h));
  return m;
}

Motion replace_steps(const robot::Robot& robot, const Motion& old, std::size_t keep, std::vector<scene::Step> tail) {
  ensure(keep <= old.steps.size(), "replace_steps: keeping more steps than there are");
  std::vector<scene::Step> steps(old.steps.begin(), old.steps.begin() + static_cast<std::ptrdiff_t>(keep));
  steps.insert(steps.end(), tail.begin(), tail.end());
  Motion m = raw_motion(robot, old.start, std::move(steps));
  for (std::size_t j = 0; j + 2 <= 2 * keep && j < old.seq.overlaps().size(); ++j)
    m.seq.set_overlap(j, old.seq.overlaps()[j]);
  m.searched_overlaps = std::min(old.searched_overlaps, keep == 0 ? 0 : 2 * keep - 1);
  return m;
}

double splice_time(const Motion& old, const Motion& next, std::size_t d) {
  ensure(d < old.seq.size() && d < next.seq.size(), "splice_time: no such half-step");
  return std::min(old.seq.start(d), next.seq.start(d));
}

wpg::Sample sample_at(const robot::Robot& robot, const Motion& motion, double t) {
  std::vector<wpg::Sample> s(1);
  s[0].t = t;
  s[0].state = motion.seq.at(std::min(t, motion.duration()));
  wpg::solve_ik(robot, s);
  return s[0];
}

scene::Plan to_plan(const Motion& motion, const scene::Goal& goal) {
  scene::Plan p;
  p.planner = "replanner";
  p.first_support = motion.start.foot;
  p.steps = motion.steps;
  p.footprints = motion.footprints;
  const scene::Footprint& last = motion.footprints.back();
  p.found = std::hypot(last.x - goal.x, last.y - goal.y) <= goal.radius;
  if (p.found) p.cost = static_cast<double>(p.steps.size());
  return p;
}

}  // namespace footlab::planners::replanning
