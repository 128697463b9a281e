#include "planners/wpg/feasibility.hpp"

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cmath>
#include <limits>

namespace footlab::planners::wpg {

namespace {
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
bool same_waist(const State& a, const State& b) {
  return same_bits(a.com.x(), b.com.x()) && same_bits(a.com.y(), b.com.y()) && same_bits(a.waist_z, b.waist_z) &&
         same_bits(a.waist_yaw, b.waist_yaw) && same_bits(a.waist_offset.x(), b.waist_offset.x()) &&
         same_bits(a.waist_offset.y(), b.waist_offset.y());
}
bool same_leg(const robot::JointVector& a, const robot::JointVector& b, Side side) {
  for (int j = 0; j < robot::kLegJoints; ++j)
    if (!same_bits(a[robot::joint_index(side, j)], b[robot::joint_index(side, j)])) return false;
  return true;
}
}  // namespace

std::vector<robot::BodyFrames> body_frames(const robot::Robot& robot, const std::vector<Sample>& samples) {
  // The frames are a function of the waist pose and the joint angles: a sample whose waist
  // is the previous sample's (bit for bit) keeps the previous frames of the waist and of every
  // leg whose angles did not change (a support leg while the other foot swings, both legs
  // while the CoM rests between two ZMP shifts): the same bits as robot::body_frames.
  std::vector<robot::BodyFrames> frames;
  frames.reserve(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (i == 0) {
      frames.push_back(robot::body_frames(robot, waist_pose(robot, samples[0].state), samples[0].q));
      continue;
    }
    frames.push_back(frames.back());
    next_body_frames(robot, samples[i - 1], samples[i], frames.back());
  }
  return frames;
}

void next_body_frames(const robot::Robot& robot, const Sample& previous, const Sample& s, robot::BodyFrames& frames) {
  if (!same_waist(s.state, previous.state)) {
    frames = robot::body_frames(robot, waist_pose(robot, s.state), s.q);
    return;
  }
  for (Side side : {Side::right, Side::left})
    if (!same_leg(s.q, previous.q, side))
      robot::set_leg_frames(frames, side, robot::leg_frames(robot, side, frames.link[robot::waist], robot::leg_angles(s.q, side)));
}

std::vector<Eigen::Vector2d> multibody_zmp(const robot::Robot& robot, const std::vector<Sample>& samples) {
  return multibody_zmp(robot, samples, body_frames(robot, samples));
}

std::vector<Eigen::Vector2d> multibody_zmp(const robot::Robot& robot, const std::vector<Sample>& samples,
                                           const std::vector<robot::BodyFrames>& frames) {
  const std::size_t n = samples.size();
  std::vector<robot::MassPoints> m(n);
  for (std::size_t i = 0; i < n; ++i) m[i] = robot::mass_points(robot, frames[i]);
  std::vector<Eigen::Vector2d> zmp(n, Eigen::Vector2d::Zero());
  if (n < 3) return zmp;
  const double g = robot.gait.g;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t c = std::clamp<std::size_t>(i, 1, n - 2);  // ends: the neighbour's stencil
    const double hm = samples[c].t - samples[c - 1].t, hp = samples[c + 1].t - samples[c].t;
    double num_x = 0, num_y = 0, den = 0;
    for (int k = 0; k < robot::kLinks; ++k) {
      const Eigen::Vector3d& p = m[i].position[k];
      const Eigen::Vector3d a = 2 * ((m[c + 1].position[k] - m[c].position[k]) / hp -
                                     (m[c].position[k] - m[c - 1].position[k]) / hm) / (hm + hp);
      const double mk = m[i].mass[k];
      num_x += mk * (p.x() * (a.z() + g) - p.z() * a.x());
      num_y += mk * (p.y() * (a.z() + g) - p.z() * a.y());
      den += mk * (a.z() + g);
    }
    zmp[i] = {num_x / den, num_y / den};
  }
  return zmp;
}

namespace {
// `frames_of(i)`: the body frames of sample i.
template <class Frames>
KinematicSummary summarise(const robot::Robot& robot, const robot::SelfCollision& collision,
                           const std::vector<Sample>& samples, bool stop_at_violation, Frames frames_of) {
  KinematicScan scan(robot, collision);  // the samples in order: one motion
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].reachable) scan.add(samples[i], frames_of(i));
    else scan.add(samples[i], robot::BodyFrames{});
    if (stop_at_violation && !scan.summary().feasible()) return scan.summary();
  }
  return scan.summary();
}
}  // namespace

KinematicSummary kinematic_summary(const robot::Robot& robot, const robot::SelfCollision& collision,
                                   const std::vector<Sample>& samples, bool stop_at_violation) {
  // Frames on demand: a violation may stop the scan early.
  return summarise(robot, collision, samples, stop_at_violation, [&](std::size_t i) {
    return robot::body_frames(robot, waist_pose(robot, samples[i].state), samples[i].q);
  });
}

Feasibility evaluate_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 const std::vector<Sample>& samples, const Margins& margins) {
  Feasibility f;
  f.samples = samples.size();
  // The body frames once, for both the self-collision distances and the multibody ZMP.
  const std::vector<robot::BodyFrames> frames = body_frames(robot, samples);
  const KinematicSummary k =
      summarise(robot, collision, samples, false, [&](std::size_t i) -> const robot::BodyFrames& { return frames[i]; });
  f.reachable = k.reachable;
  f.min_self_distance = k.min_self_distance;
  f.min_joint_margin = k.min_joint_margin;
  if (f.reachable && samples.size() >= 3) {
    const std::vector<Eigen::Vector2d> zmp = multibody_zmp(robot, samples, frames);
    double integral = 0, prev = 0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double d = (zmp[i] - samples[i].state.zmp).norm();
      f.max_zmp_deviation = std::max(f.max_zmp_deviation, d);
      if (i > 0) integral += 0.5 * (d * d + prev * prev) * (samples[i].t - samples[i - 1].t);
      prev = d;
    }
    f.mean_square_deviation = integral / (samples.back().t - samples.front().t);
  }
  f.sc_term = f.min_self_distance - margins.sc;
  f.jl_term = f.min_joint_margin - margins.jl;
  f.zd_term = margins.zd - f.max_zmp_deviation;
  f.vz_term = margins.vz - f.mean_square_deviation;
  f.f_sigma = f.reachable ? std::min({f.sc_term, f.jl_term, f.zd_term, f.vz_term})
                          : -std::numeric_limits<double>::infinity();
  return f;
}

support::Json Feasibility::to_json() const {
  auto num = [](double v) { return std::isfinite(v) ? support::Json(v) : support::Json(nullptr); };
  return {{"reachable", reachable},
          {"f_sigma", num(f_sigma)},
          {"terms",
           {{"self_collision", {{"min_distance_m", num(min_self_distance)}, {"term", num(sc_term)}}},
            {"joint_limits", {{"min_margin_rad", num(min_joint_margin)}, {"term", num(jl_term)}}},
            {"zmp_deviation", {{"max_m", num(max_zmp_deviation)}, {"term", num(zd_term)}}},
            {"zmp_variance", {{"mean_square_m2", num(mean_square_deviation)}, {"term", num(vz_term)}}}}},
          {"samples", samples}};
}

}  // namespace footlab::planners::wpg
