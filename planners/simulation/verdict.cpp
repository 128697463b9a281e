#include "planners/simulation/verdict.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

namespace footlab::planners::simulation {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char text[200];
  std::snprintf(text, sizeof text, fmt, a, b, c);
  return text;
}

// The bottom face of the foot's collision box (the sole that touches the floor), in the foot frame.
struct Sole {
  Eigen::Vector2d centre, half;
  double z = 0;
  std::array<Eigen::Vector3d, 4> corners() const {
    return {Eigen::Vector3d(centre.x() - half.x(), centre.y() - half.y(), z),
            Eigen::Vector3d(centre.x() + half.x(), centre.y() - half.y(), z),
            Eigen::Vector3d(centre.x() + half.x(), centre.y() + half.y(), z),
            Eigen::Vector3d(centre.x() - half.x(), centre.y() + half.y(), z)};
  }
  // Distance from a point of the sole's plane (foot frame) inside the outline to the outline.
  double inset(const Eigen::Vector3d& local) const {
    return std::min(half.x() - std::abs(local.x() - centre.x()), half.y() - std::abs(local.y() - centre.y()));
  }
};

Sole sole_of(const robot::Robot& robot) {
  const robot::Box& b = robot.foot_box;
  return {b.centre.head<2>(), b.size.head<2>() / 2, b.centre.z() - b.size.z() / 2};
}

bool loaded(const FootRecord& f, const Thresholds& th) { return f.force.z() > th.loaded_force; }

// The largest horizontal slide of a loaded sole's corners since the foot became loaded.
double max_slip(const SimulationTrace& trace, const Sole& sole, int side, const Thresholds& th) {
  double worst = 0;
  bool was_loaded = false;
  std::array<Eigen::Vector3d, 4> anchor;
  for (const SimulatedSample& s : trace.samples) {
    const FootRecord& f = s.foot[side];
    if (!loaded(f, th)) {
      was_loaded = false;
      continue;
    }
    const std::array<Eigen::Vector3d, 4> local = sole.corners();
    std::array<Eigen::Vector3d, 4> world;
    for (int i = 0; i < 4; ++i) world[i] = f.sole.apply(local[i]);
    if (!was_loaded) anchor = world, was_loaded = true;
    for (int i = 0; i < 4; ++i) worst = std::max(worst, (world[i] - anchor[i]).head<2>().norm());
  }
  return worst;
}

// The longest stretch of consecutive samples in which a loaded foot's CoP is at its sole's edge.
double max_edge_time(const SimulationTrace& trace, const Sole& sole, int side, const Thresholds& th) {
  double worst = 0, since = 0;
  bool at_edge = false;
  for (const SimulatedSample& s : trace.samples) {
    const FootRecord& f = s.foot[side];
    bool edge = false;
    if (loaded(f, th)) {
      const Eigen::Vector3d cop(f.cop.x(), f.cop.y(), f.sole.p.z());
      edge = sole.inset(f.sole.R.transpose() * (cop - f.sole.p)) <= th.edge_band;
    }
    if (edge && !at_edge) since = s.t;
    if (edge) worst = std::max(worst, s.t - since);
    at_edge = edge;
  }
  return worst;
}

}  // namespace

double waist_tilt(const robot::Pose& waist) { return std::acos(std::clamp(waist.R(2, 2), -1.0, 1.0)); }

bool has_fallen(const robot::Pose& waist, const Thresholds& th) {
  return waist_tilt(waist) > th.max_tilt_deg * kDeg || waist.p.z() < th.min_waist_height;
}

SimulationVerdict judge(const robot::Robot& robot, const SimulationTrace& trace, const Thresholds& th) {
  SimulationVerdict v;
  v.min_waist_height = trace.samples.empty() ? 0 : trace.samples.front().waist.p.z();
  double zmp_sq = 0;
  int zmp_n = 0;
  for (const SimulatedSample& s : trace.samples) {
    v.min_waist_height = std::min(v.min_waist_height, s.waist.p.z());
    v.max_tilt_deg = std::max(v.max_tilt_deg, waist_tilt(s.waist) / kDeg);
    if (!v.fell && has_fallen(s.waist, th)) v.fell = true, v.fall_time = s.t;
    if (v.fell) continue;  // after a fall, tracking and ZMP say nothing more
    for (int j = 0; j < robot::kJoints; ++j) v.max_tracking_error = std::max(v.max_tracking_error, std::abs(s.q[j] - s.q_ref[j]));
    if (s.zmp && s.planned_zmp) {
      const double d = (*s.zmp - *s.planned_zmp).norm();
      v.max_zmp_distance = std::max(v.max_zmp_distance, d);
      zmp_sq += d * d, ++zmp_n;
    }
  }
  v.rms_zmp_distance = zmp_n ? std::sqrt(zmp_sq / zmp_n) : 0;
  const Sole sole = sole_of(robot);
  for (int side = 0; side < 2; ++side) {
    v.max_slip = std::max(v.max_slip, max_slip(trace, sole, side, th));
    v.max_edge_time = std::max(v.max_edge_time, max_edge_time(trace, sole, side, th));
  }
  v.slipped = v.max_slip > th.max_slip;
  v.obstacle_contacts = static_cast<int>(trace.obstacle_contacts.size());

  if (v.fell)
    v.reasons.push_back(format("fell at t = %.3f s (waist tilt up to %.1f deg, height down to %.3f m)", v.fall_time,
                               v.max_tilt_deg, v.min_waist_height));
  if (v.slipped) v.reasons.push_back(format("a loaded sole slid %.1f mm (more than %.1f mm)", v.max_slip * 1e3, th.max_slip * 1e3));
  if (v.max_edge_time > th.max_edge_time)
    v.reasons.push_back(format("a centre of pressure stayed at a sole's edge for %.0f ms (more than %.0f ms)",
                               v.max_edge_time * 1e3, th.max_edge_time * 1e3));
  if (v.obstacle_contacts > 0) {
    const ObstacleContact& c = trace.obstacle_contacts.front();
    v.reasons.push_back(std::to_string(v.obstacle_contacts) + " contact(s) other than a sole on the floor, the first " +
                        body_name(c.link) + " with " + body_name(c.other) + format(" at t = %.3f s", c.t));
  }
  return v;
}

support::Json verdict_json(const SimulationVerdict& v, const Thresholds& th) {
  return {{"passed", v.passed()},
          {"reasons", v.reasons},
          {"fell", v.fell},
          {"fall_time_s", v.fell ? support::Json(v.fall_time) : support::Json(nullptr)},
          {"slipped", v.slipped},
          {"obstacle_contacts", v.obstacle_contacts},
          {"max_slip_m", v.max_slip},
          {"max_cop_edge_time_s", v.max_edge_time},
          {"max_zmp_distance_m", v.max_zmp_distance},
          {"rms_zmp_distance_m", v.rms_zmp_distance},
          {"max_tracking_error_rad", v.max_tracking_error},
          {"min_waist_height_m", v.min_waist_height},
          {"max_waist_tilt_deg", v.max_tilt_deg},
          {"thresholds",
           {{"max_tilt_deg", th.max_tilt_deg}, {"min_waist_height_m", th.min_waist_height}, {"max_slip_m", th.max_slip},
            {"max_cop_edge_time_s", th.max_edge_time}, {"cop_edge_band_m", th.edge_band},
            {"loaded_force_n", th.loaded_force}}}};
}

}  // namespace footlab::planners::simulation
