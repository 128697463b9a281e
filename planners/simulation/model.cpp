#include "planners/simulation/model.hpp"

#include "support/error.hpp"
#include "support/yaml.hpp"

namespace footlab::planners::simulation {

using support::JsonField;

namespace {

double positive(const JsonField& f) {
  const double v = f.as_double();
  if (!(v > 0)) f.fail("must be positive");
  return v;
}
double non_negative(const JsonField& f) {
  const double v = f.as_double();
  if (!(v >= 0)) f.fail("must not be negative");
  return v;
}
Eigen::Vector3d moments(const JsonField& f) {
  if (f.expect_array(3) != 3) f.fail("expected [Ixx, Iyy, Izz]");
  return {positive(f[0]), positive(f[1]), positive(f[2])};
}
LegArray per_joint(const JsonField& f) {
  if (f.expect_array(robot::kLegJoints) != robot::kLegJoints) f.fail("expected 6 values, one per joint of a leg");
  LegArray a{};
  for (int j = 0; j < robot::kLegJoints; ++j) a[j] = positive(f[j]);
  return a;
}
support::Json leg_json(const LegArray& a) { return support::Json(std::vector<double>(a.begin(), a.end())); }

}  // namespace

SimulationModel load_simulation_model(const std::filesystem::path& robot_file) {
  const support::Json doc = support::read_yaml_file(robot_file);
  const JsonField root(doc, robot_file.string());
  if (!root.has("simulation")) root.fail("no \"simulation\" section (the rigid-body model: docs/simulation.md)");
  const JsonField s = root["simulation"];
  s.expect_keys({"inertia", "hip_link", "torque_limit", "servo_bandwidth", "control_rate", "settle_time", "hold_time", "sole",
                 "stabilizer"});
  SimulationModel m;
  m.source = robot_file.string();
  const JsonField inertia = s["inertia"];
  inertia.expect_keys({"waist", "thigh", "shin", "foot"});
  m.inertia[robot::waist] = moments(inertia["waist"]);
  for (int thigh : {robot::right_thigh, robot::left_thigh}) {
    m.inertia[thigh] = moments(inertia["thigh"]);
    m.inertia[thigh + 1] = moments(inertia["shin"]);
    m.inertia[thigh + 2] = moments(inertia["foot"]);
  }
  const JsonField hip = s["hip_link"];
  hip.expect_keys({"mass", "inertia"});
  m.hip_link_mass = positive(hip["mass"]);
  m.hip_link_inertia = moments(hip["inertia"]);
  m.torque_limit = per_joint(s["torque_limit"]);
  m.servo_bandwidth = positive(s["servo_bandwidth"]);
  m.control_rate = positive(s["control_rate"]);
  if (m.control_rate < 100) s["control_rate"].fail("must be at least 100 Hz");
  m.settle_time = non_negative(s["settle_time"]);
  m.hold_time = non_negative(s["hold_time"]);
  const JsonField sole = s["sole"];
  sole.expect_keys({"thickness", "stiffness", "damping", "tangential_stiffness", "tangential_damping", "grid"});
  m.sole.thickness = positive(sole["thickness"]);
  m.sole.stiffness = positive(sole["stiffness"]);
  m.sole.damping = non_negative(sole["damping"]);
  m.sole.tangential_stiffness = positive(sole["tangential_stiffness"]);
  m.sole.tangential_damping = non_negative(sole["tangential_damping"]);
  const JsonField grid = sole["grid"];
  if (grid.expect_array(2) != 2) grid.fail("expected [points along the length, points across the width]");
  m.sole.grid_x = static_cast<int>(grid[0].as_int64());
  m.sole.grid_y = static_cast<int>(grid[1].as_int64());
  if (m.sole.grid_x < 2 || m.sole.grid_y < 2 || m.sole.grid_x > 100 || m.sole.grid_y > 100)
    grid.fail("expected 2 to 100 points each way");
  const JsonField st = s["stabilizer"];
  st.expect_keys({"desired_zmp", "ankle_pitch_damping", "ankle_roll_damping", "relax_time", "light_load", "cop_margin"});
  const std::string desired = st["desired_zmp"].as_string();
  if (desired != "planned" && desired != "multibody") st["desired_zmp"].fail("expected \"planned\" or \"multibody\"");
  m.stabilizer.desired_zmp = desired == "planned" ? DesiredZmp::planned : DesiredZmp::multibody;
  m.stabilizer.pitch_damping = positive(st["ankle_pitch_damping"]);
  m.stabilizer.roll_damping = positive(st["ankle_roll_damping"]);
  m.stabilizer.relax_time = positive(st["relax_time"]);
  m.stabilizer.light_load = positive(st["light_load"]);
  m.stabilizer.cop_margin = non_negative(st["cop_margin"]);
  return m;
}

support::Json SimulationModel::to_json() const {
  return {{"file", source},
          {"control_rate_hz", control_rate},
          {"servo_bandwidth_per_s", servo_bandwidth},
          {"torque_limit", leg_json(torque_limit)},
          {"settle_time_s", settle_time},
          {"hold_time_s", hold_time},
          {"hip_link_mass", hip_link_mass},
          {"sole",
           {{"thickness_m", sole.thickness},
            {"stiffness_n_per_m", sole.stiffness},
            {"damping_ns_per_m", sole.damping},
            {"tangential_stiffness_n_per_m", sole.tangential_stiffness},
            {"tangential_damping_ns_per_m", sole.tangential_damping},
            {"grid", {sole.grid_x, sole.grid_y}}}},
          {"stabilizer",
           {{"desired_zmp", stabilizer.desired_zmp == DesiredZmp::planned ? "planned" : "multibody"},
            {"ankle_pitch_damping_nms_per_rad", stabilizer.pitch_damping},
            {"ankle_roll_damping_nms_per_rad", stabilizer.roll_damping},
            {"relax_time_s", stabilizer.relax_time},
            {"light_load_n", stabilizer.light_load},
            {"cop_margin_m", stabilizer.cop_margin}}}};
}

std::string to_string(Detector d) {
  return d == Detector::fcl ? "fcl" : d == Detector::fcl_mesh ? "fcl-mesh" : "dart";
}

Detector parse_detector(const std::string& text, const std::string& where) {
  if (text == "fcl") return Detector::fcl;
  if (text == "fcl-mesh") return Detector::fcl_mesh;
  if (text == "dart") return Detector::dart;
  throw InputError(where, "expected \"fcl\", \"fcl-mesh\" or \"dart\", got \"" + text + "\"");
}

}  // namespace footlab::planners::simulation
