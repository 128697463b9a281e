#include "planners/continuous/motion.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "planners/continuous/box_sizing.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/waist_drop.hpp"

namespace footlab::planners::continuous {

using robot::Side;

namespace {
wpg::Placement placement(const FootPose& f) { return {f.p.x, f.p.y, f.theta}; }
}  // namespace

std::vector<wpg::HalfStep> transition_half_steps(const robot::Robot& robot, const Footprint& s, const Footprint& l) {
  // The transition lowers the waist as wpg::make_walk does (waist_drop.hpp: the mirrored step of
  // a right support lowers it as much), so that a long step keeps its knees bent (§6.7.3).
  const wpg::Placement step = relative_placement(s.pose, l.pose);
  const double side = robot::lateral_sign(s.foot);
  const wpg::HalfStepShape shape{robot.gait.via_z, wpg::waist_drop(robot, {step.x, side * step.y, side * step.yaw})};
  return {wpg::HalfStep(robot, wpg::HalfStepKind::downward, s.foot, placement(s.pose), step, wpg::BoundarySolve::at_rest, shape),
          wpg::HalfStep(robot, wpg::HalfStepKind::upward, l.foot, placement(l.pose), relative_placement(l.pose, s.pose),
                        wpg::BoundarySolve::at_rest, shape)};
}

wpg::Sequence raw_walk(const robot::Robot& robot, const std::vector<Footprint>& f) {
  std::vector<wpg::HalfStep> h;
  for (std::size_t k = 0; k + 1 < f.size(); ++k)
    for (wpg::HalfStep& x : transition_half_steps(robot, f[k], f[k + 1])) h.push_back(std::move(x));
  return wpg::Sequence(std::move(h));
}

RawTransitionCheck check_raw_transition(const robot::Robot& raw, const robot::SelfCollision& self, const ContinuousModel& m,
                                        const Footprint& support, const Footprint& landing,
                                        const scene::RobotBoxCollision* boxes) {
  RawTransitionCheck r;
  // A point inside the lower box (no margin) of a placement: the box's floor rectangle.
  auto outside = [&](const FootPose& place, double x, double y, double pad) {
    const Vec2 q = rotate(Vec2{x, y} - place.p, -place.theta);
    const double dx = std::abs(q.x - m.lower.centre_x) + pad - m.lower.length / 2, dy = std::abs(q.y) + pad - m.lower.width / 2;
    return std::max({dx, dy, 0.0});
  };
  const wpg::Sequence seq(transition_half_steps(raw, support, landing));
  const std::vector<wpg::Sample> samples = wpg::sample(raw, seq, raw.gait.sample_dt);
  r.f_sigma = wpg::evaluate_feasibility(raw, self, samples).f_sigma;
  std::optional<scene::RobotBoxCollision::Sweep> sweep;
  if (boxes) sweep.emplace(raw, *boxes);
  for (const wpg::Sample& s : samples) {
    if (!s.reachable) continue;
    const robot::BodyFrames fr = robot::body_frames(raw, wpg::waist_pose(raw, s.state), s.q);
    if (sweep && !r.meets_box && sweep->collides(fr)) r.meets_box = true;
    for (const Side side : {Side::left, Side::right}) {
      if (s.state.foot[static_cast<int>(side)].z() >= m.h_m) continue;
      // The foot's placement: the support or the landing footprint for its side; the lifting
      // foot of the upward half-step is the support (the other side).
      const FootPose& place = support.foot == side ? support.pose : landing.pose;
      const int thigh = side == Side::left ? robot::left_thigh : robot::right_thigh;
      for (int link = thigh; link < thigh + 3; ++link) {
        const robot::Pose& P = fr.link[link];
        if (link == thigh + 2) {
          const robot::Box& b = raw.foot_box;
          for (int i = 0; i < 8; ++i) {
            const Eigen::Vector3d c = P.apply(b.centre + Eigen::Vector3d((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5).cwiseProduct(b.size));
            if (c.z() < m.h_m) r.outside_lower_box = std::max(r.outside_lower_box, outside(place, c.x(), c.y(), 0));
          }
        } else {
          const robot::Capsule& c = link == thigh ? raw.thigh_capsule : raw.shin_capsule;
          for (int i = 0; i <= 16; ++i) {
            const Eigen::Vector3d p = P.apply({0, 0, -(c.from + (c.to - c.from) * i / 16.0)});
            if (p.z() - c.radius < m.h_m) r.outside_lower_box = std::max(r.outside_lower_box, outside(place, p.x(), p.y(), c.radius));
          }
        }
      }
    }
  }
  return r;
}

RawStepCheck check_raw_walk(const robot::Robot& raw, const Validity& v, const std::vector<Footprint>& f) {
  RawStepCheck r;
  const robot::SelfCollision self(raw);
  for (std::size_t k = 0; k < f.size(); ++k)
    if (!v.lower_box_free(f[k].pose) && r.failure.empty()) r.failure = "footprint " + std::to_string(k) + ": lower box not free";
  for (std::size_t k = 0; k + 1 < f.size(); ++k) {
    ++r.transitions;
    const RawTransitionCheck t = check_raw_transition(raw, self, v.model(), f[k], f[k + 1]);
    if (t.f_sigma < r.worst_f_sigma) r.worst_f_sigma = t.f_sigma, r.worst_transition = k;
    r.worst_outside_lower_box = std::max(r.worst_outside_lower_box, t.outside_lower_box);
  }
  if (r.failure.empty() && r.worst_f_sigma < 0) r.failure = "transition " + std::to_string(r.worst_transition) + ": f_sigma < 0";
  if (r.failure.empty() && r.worst_outside_lower_box > 0) r.failure = "a leg leaves its lower boxes below h_m";
  return r;
}

wpg::TrajectoryCheck body_check(const robot::Robot& robot, const robot::SelfCollision& self,
                                const scene::RobotBoxCollision& boxes) {
  const wpg::TrajectoryCheck kinematic = wpg::kinematic_check(robot, self);
  return [&robot, &boxes, kinematic](const wpg::Sequence& seq, double a, double b) {
    if (!kinematic(seq, a, b)) return false;
    const double dt = robot.gait.sample_dt;
    for (const wpg::Sample& s : wpg::sample(robot, seq, dt, std::ceil(a / dt - 1e-9) * dt, b)) {
      // No foot slides: a foot that moves horizontally (over 1 mm per sample) is at least
      // kSwingClearance above the floor (the smoothing of today's wpg would otherwise drag the
      // swing foot along the floor, issue 12).
      for (int f = 0; f < 2; ++f)
        if (s.state.foot[f].z() < kSwingClearance && s.state.foot_velocity[f].head<2>().norm() * dt > 1e-3) return false;
      if (boxes.collides(robot::body_frames(robot, wpg::waist_pose(robot, s.state), s.q))) return false;
    }
    return true;
  };
}

wpg::OverlapSearch smooth_overlap(const robot::Robot& robot, wpg::Sequence& seq, std::size_t k,
                                  const wpg::TrajectoryCheck& check, int max_evaluations) {
  const double bound = wpg::overlap_bound(robot, seq, k);
  wpg::Sequence trial = seq;
  const wpg::OverlapSearch s = wpg::largest_acceptable_overlap(
      bound,
      [&](double d) {
        trial.set_overlap(k, d);
        if (!wpg::ground_contact_acceptable(robot, trial)) return false;
        return check(trial, trial.start(k), trial.start(k + 1) + trial.half_step(k + 1).duration());
      },
      max_evaluations);
  seq.set_overlap(k, s.delta);
  return s;
}

}  // namespace footlab::planners::continuous
