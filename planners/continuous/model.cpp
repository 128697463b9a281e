#include "planners/continuous/model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "planners/wpg/profile.hpp"
#include "support/error.hpp"
#include "support/yaml.hpp"

namespace footlab::planners::continuous {

using support::JsonField;

geometry::PhiParams PhiShape::params() const {
  geometry::PhiParams p;
  p.r = geometry::rational_from_double(r);
  p.h = geometry::rational_from_double(h);
  return p;
}

double part_depth(const PhiShape& phi, const geometry::PhiConfig& c, geometry::Part part, geometry::Vec2 p) {
  const double scale = part == geometry::Part::left ? 1 - c.delta : 1 + c.delta;
  const geometry::Vec2 n{-std::sin(c.theta), std::cos(c.theta)};
  const double along = geometry::dot(n, p - c.c) * (part == geometry::Part::left ? 1 : -1);
  return std::min(scale * phi.r / 2 - geometry::distance(p, c.c), along - scale * phi.h / 2);
}

namespace {
double positive(const JsonField& f) {
  const double v = f.as_double();
  if (!(v > 0)) f.fail("must be positive");
  return v;
}
}  // namespace

ContinuousModel load_continuous_model(const std::filesystem::path& robot_file) {
  const support::Json doc = support::read_yaml_file(robot_file);
  const JsonField root(doc, robot_file.string());
  const JsonField c = root["continuous"];
  c.expect_keys({"h_m", "phi", "lower_box", "upper_box", "raw_step", "beyond_phi_reach", "margins", "upper_body"});
  ContinuousModel m;
  m.source = robot_file.string();
  m.h_m = positive(c["h_m"]);

  const JsonField phi = c["phi"];
  phi.expect_keys({"r", "h", "delta_max", "yaw_tolerance_deg"});
  m.phi.r = positive(phi["r"]);
  m.phi.h = positive(phi["h"]);
  if (!(m.phi.h < m.phi.r)) phi["h"].fail("must be below r (Φ would be empty)");
  m.phi.delta_max = phi["delta_max"].as_double();
  if (!(m.phi.delta_max >= 0 && m.phi.delta_max < 1)) phi["delta_max"].fail("must lie in [0, 1)");
  m.phi.yaw_tolerance = phi["yaw_tolerance_deg"].as_double() * std::numbers::pi / 180;
  if (!(m.phi.yaw_tolerance >= 0 && m.phi.yaw_tolerance < std::numbers::pi / 4))
    phi["yaw_tolerance_deg"].fail("must lie in [0, 45)");

  const JsonField lb = c["lower_box"];
  lb.expect_keys({"length", "width", "centre_x"});
  m.lower = {positive(lb["length"]), positive(lb["width"]), lb["centre_x"].as_double()};
  const JsonField ub = c["upper_box"];
  ub.expect_keys({"length", "width", "centre_x", "top"});
  m.upper = {positive(ub["length"]), positive(ub["width"]), ub["centre_x"].as_double(), positive(ub["top"])};
  if (!(m.upper.top > m.h_m)) ub["top"].fail("must be above h_m");

  const JsonField raw = c["raw_step"];
  raw.expect_keys({"via_z", "clearance", "T", "t1"});
  m.raw = {positive(raw["via_z"]), raw["clearance"].as_double(), positive(raw["T"]), positive(raw["t1"])};
  if (!(2 * m.raw.t1 < m.raw.T)) raw["t1"].fail("must be below T/2");
  if (!(m.raw.clearance >= 0)) raw["clearance"].fail("must be non-negative");
  if (!(m.raw.via_z > m.h_m + m.raw.clearance)) raw["via_z"].fail("must exceed h_m + clearance (∩-shaped swing)");

  const JsonField reach = c["beyond_phi_reach"];
  reach.expect_keys({"x_max", "lateral_min", "lateral_max", "yaw_max_deg"});
  m.beyond_phi_reach = {positive(reach["x_max"]), positive(reach["lateral_min"]), positive(reach["lateral_max"]),
                        positive(reach["yaw_max_deg"]) * std::numbers::pi / 180};
  if (!(m.beyond_phi_reach.lateral_min < m.beyond_phi_reach.lateral_max)) reach["lateral_max"].fail("must exceed lateral_min");

  const JsonField mg = c["margins"];
  mg.expect_keys({"planning", "construction"});
  m.planning_margin = mg["planning"].as_double();
  m.construction_margin = mg["construction"].as_double();
  if (!(m.construction_margin >= 0)) mg["construction"].fail("must be non-negative");
  if (!(m.planning_margin > m.construction_margin)) mg["planning"].fail("must exceed the construction margin (§6.7.2)");

  const JsonField body = c["upper_body"];
  body.expect_keys({"length", "width"});
  m.upper_body_length = positive(body["length"]);
  m.upper_body_width = positive(body["width"]);
  return m;
}

const ContinuousModel& default_continuous_model() {
  static const ContinuousModel model = load_continuous_model(robot::default_robot_path());
  return model;
}

double raw_lift_fraction(const ContinuousModel& model) {
  const double target = (model.h_m + model.raw.clearance) / model.raw.via_z;  // < 1 (checked on load)
  double lo = 0, hi = 1;  // B is increasing on [0, 1]
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (wpg::smooth_profile(mid).v < target ? lo : hi) = mid;
  }
  return hi;
}

robot::Robot raw_step_robot(const robot::Robot& robot, const ContinuousModel& model) {
  robot::Robot raw = robot;
  raw.gait.via_z = model.raw.via_z;
  // The half-step generator keeps the swing foot vertical until it is h_clear high (it rises
  // to via_z over the share rise_fraction of the swing): the ∩ shape is h_clear = h_m +
  // clearance. No extra wait at via_z (lift_fraction 0): the swing would only get faster.
  raw.gait.h_clear = model.h_m + model.raw.clearance;
  raw.gait.lift_fraction = 0;
  raw.gait.T = model.raw.T;
  raw.gait.t1 = model.raw.t1;
  // A transition that lowers the waist (long steps, waist_drop.hpp) needs ZMP shifts at least t1
  // apart under smoothing, as the robot file's loader requires of the robot's own gait.
  if (raw.gait.max_waist_drop > 0) raw.gait.min_shift_gap = std::max(raw.gait.min_shift_gap, raw.gait.t1);
  return raw;
}

}  // namespace footlab::planners::continuous
