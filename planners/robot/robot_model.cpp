#include "planners/robot/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/error.hpp"
#include "support/yaml.hpp"

#ifndef FOOTLAB_ROBOT_DIR
#error "FOOTLAB_ROBOT_DIR must be defined by planners/robot/CMakeLists.txt"
#endif

namespace footlab::planners::robot {

const std::array<const char*, kLegJoints> kLegJointNames = {
    "hip_yaw", "hip_roll", "hip_pitch", "knee", "ankle_pitch", "ankle_roll"};

double GaitParameters::omega() const { return std::sqrt(g / z_c); }

std::string to_string(Side s) { return s == Side::left ? "left" : "right"; }

namespace {

using support::JsonField;

double positive(const JsonField& f) {
  const double v = f.as_double();
  if (!(v > 0)) f.fail("must be positive");
  return v;
}

Eigen::Vector3d vector3(const JsonField& f) {
  if (f.expect_array(3) != 3) f.fail("expected 3 numbers");
  return {f[0].as_double(), f[1].as_double(), f[2].as_double()};
}

PointMass point_mass(const JsonField& f) {
  f.expect_keys({"mass", "com"});
  return {positive(f["mass"]), vector3(f["com"])};
}

Box box(const JsonField& f) {
  f.expect_keys({"box", "centre"});
  Box b{vector3(f["box"]), vector3(f["centre"])};
  if (b.size.minCoeff() <= 0) f["box"].fail("sizes must be positive");
  return b;
}

Capsule capsule(const JsonField& f) {
  f.expect_keys({"capsule_radius", "from", "to"});
  Capsule c{positive(f["capsule_radius"]), f["from"].as_double(), f["to"].as_double()};
  if (!(c.to > c.from)) f["to"].fail("must exceed 'from'");
  return c;
}

}  // namespace

Robot load_robot(const std::filesystem::path& path) {
  const support::Json doc = support::read_yaml_file(path);
  const JsonField root(doc, path.string());
  root.expect_keys({"name", "legs", "joints", "masses", "collision", "gait", "continuous", "simulation"});  // "continuous": planners/continuous; "simulation": planners/simulation
  Robot r;
  r.source = path.string();
  r.name = root["name"].as_string();

  const JsonField legs = root["legs"];
  legs.expect_keys({"hip_offset_y", "hip_offset_z", "thigh_length", "shin_length", "ankle_height",
                    "foot_length", "foot_width"});
  r.legs.hip_offset_y = positive(legs["hip_offset_y"]);
  r.legs.hip_offset_z = legs["hip_offset_z"].as_double();
  r.legs.thigh_length = positive(legs["thigh_length"]);
  r.legs.shin_length = positive(legs["shin_length"]);
  r.legs.ankle_height = positive(legs["ankle_height"]);
  r.legs.foot_length = positive(legs["foot_length"]);
  r.legs.foot_width = positive(legs["foot_width"]);

  const JsonField joints = root["joints"];
  if (joints.expect_array(kLegJoints) != kLegJoints) joints.fail("expected 6 joints");
  constexpr double deg = std::numbers::pi / 180;
  for (int j = 0; j < kLegJoints; ++j) {
    const JsonField jf = joints[j];
    jf.expect_keys({"name", "lower", "upper"});
    if (jf["name"].as_string() != kLegJointNames[j])
      jf["name"].fail(std::string("expected '") + kLegJointNames[j] + "' (the joint order is fixed)");
    const double lo = jf["lower"].as_double() * deg, hi = jf["upper"].as_double() * deg;
    if (!(lo < hi)) jf.fail("lower must be below upper");
    r.limits.lower[joint_index(Side::left, j)] = lo;
    r.limits.upper[joint_index(Side::left, j)] = hi;
    // Right leg: the mirror image negates yaw and roll (about z and x) and keeps pitch.
    const bool mirrored = (j == 0 || j == 1 || j == 5);
    r.limits.lower[joint_index(Side::right, j)] = mirrored ? -hi : lo;
    r.limits.upper[joint_index(Side::right, j)] = mirrored ? -lo : hi;
  }

  const JsonField masses = root["masses"];
  masses.expect_keys({"waist", "thigh", "shin", "foot"});
  r.waist_mass = point_mass(masses["waist"]);
  r.thigh_mass = point_mass(masses["thigh"]);
  r.shin_mass = point_mass(masses["shin"]);
  r.foot_mass = point_mass(masses["foot"]);

  const JsonField col = root["collision"];
  col.expect_keys({"waist", "thigh", "shin", "foot"});
  r.waist_box = box(col["waist"]);
  r.thigh_capsule = capsule(col["thigh"]);
  r.shin_capsule = capsule(col["shin"]);
  r.foot_box = box(col["foot"]);

  const JsonField gait = root["gait"];
  gait.expect_keys({"waist_height", "z_c", "g", "T", "t1", "via_y", "via_z", "lift_fraction",
                    "max_swing_speed", "sample_dt", "h_clear", "rise_fraction", "min_zmp_shift_gap", "zmp_margin",
                    "swing_heights", "knee_min_deg", "max_waist_drop"});
  GaitParameters& G = r.gait;
  G.waist_height = positive(gait["waist_height"]);
  G.z_c = positive(gait["z_c"]);
  G.g = positive(gait["g"]);
  G.T = positive(gait["T"]);
  G.t1 = positive(gait["t1"]);
  if (!(2 * G.t1 < G.T)) gait["t1"].fail("must be below T/2 (t1 < t2 = T - t1)");
  G.via_y = positive(gait["via_y"]);
  G.via_z = positive(gait["via_z"]);
  if (gait.has("lift_fraction")) {
    G.lift_fraction = gait["lift_fraction"].as_double();
    if (!(G.lift_fraction >= 0 && G.lift_fraction < 1)) gait["lift_fraction"].fail("must lie in [0, 1)");
  }
  if (gait.has("h_clear")) {
    G.h_clear = positive(gait["h_clear"]);
    if (!(G.h_clear < G.via_z)) gait["h_clear"].fail("must be below via_z (the swing foot's height at the via point)");
  }
  if (gait.has("rise_fraction")) {
    G.rise_fraction = gait["rise_fraction"].as_double();
    if (!(G.rise_fraction > 0 && G.rise_fraction <= 1)) gait["rise_fraction"].fail("must lie in (0, 1]");
  }
  if (gait.has("min_zmp_shift_gap")) {
    G.min_shift_gap = gait["min_zmp_shift_gap"].as_double();
    if (!(G.min_shift_gap >= 0 && G.min_shift_gap <= 2 * G.t1))
      gait["min_zmp_shift_gap"].fail("must lie in [0, 2 t1] (the single support of an unsmoothed step lasts 2 t1)");
  }
  if (gait.has("zmp_margin")) {
    G.zmp_margin = gait["zmp_margin"].as_double();
    if (!(G.zmp_margin >= 0)) gait["zmp_margin"].fail("must not be negative");
  }
  G.swing_heights = {G.via_z};
  if (gait.has("swing_heights")) {
    const JsonField heights = gait["swing_heights"];
    G.swing_heights.clear();
    for (std::size_t i = 0; i < heights.size(); ++i) {
      const double h = positive(heights[i]);
      if (!(h > G.h_clear)) heights[i].fail("must exceed h_clear (the foot moves horizontally only that high)");
      if (!G.swing_heights.empty() && !(h > G.swing_heights.back())) heights[i].fail("heights must increase");
      G.swing_heights.push_back(h);
    }
    if (std::find(G.swing_heights.begin(), G.swing_heights.end(), G.via_z) == G.swing_heights.end())
      heights.fail("must contain via_z (the default swing height)");
  }
  if (gait.has("knee_min_deg")) {
    G.knee_min_deg = gait["knee_min_deg"].as_double();
    if (!(G.knee_min_deg >= 0 && G.knee_min_deg < 90)) gait["knee_min_deg"].fail("must lie in [0, 90)");
  }
  if (gait.has("max_waist_drop")) {
    G.max_waist_drop = gait["max_waist_drop"].as_double();
    if (!(G.max_waist_drop >= 0 && G.max_waist_drop < G.waist_height - r.legs.ankle_height))
      gait["max_waist_drop"].fail("must lie in [0, waist_height - ankle_height)");
    if (G.max_waist_drop > 0 && !(G.min_shift_gap >= G.t1))
      gait["max_waist_drop"].fail(
          "a varying waist height needs min_zmp_shift_gap >= t1, so that the waist never moves vertically while "
          "the CoM accelerates horizontally (the pendulum's ZMP stays exact)");
  }
  G.max_swing_speed = positive(gait["max_swing_speed"]);
  G.sample_dt = positive(gait["sample_dt"]);
  const double reach = r.legs.thigh_length + r.legs.shin_length;
  if (G.waist_height - r.legs.ankle_height + r.legs.hip_offset_z >= reach)
    gait["waist_height"].fail("the legs cannot reach the ground with bent knees at this height");
  return r;
}

std::filesystem::path default_robot_path() {
  return std::filesystem::path(FOOTLAB_ROBOT_DIR) / "hrp2.yaml";
}

const Robot& default_robot() {
  static const Robot robot = load_robot(default_robot_path());
  return robot;
}

support::Json Robot::to_json() const {
  return {{"name", name},
          {"file", source},
          {"gait",
           {{"waist_height", gait.waist_height}, {"z_c", gait.z_c}, {"g", gait.g}, {"T", gait.T},
            {"t1", gait.t1}, {"t2", gait.t2()}, {"via_y", gait.via_y}, {"via_z", gait.via_z},
            {"lift_fraction", gait.lift_fraction}, {"max_swing_speed", gait.max_swing_speed},
            {"sample_dt", gait.sample_dt}, {"h_clear", gait.h_clear}, {"rise_fraction", gait.rise_fraction}, {"min_zmp_shift_gap", gait.min_shift_gap},
            {"zmp_margin", gait.zmp_margin}, {"swing_heights", gait.swing_heights},
            {"knee_min_deg", gait.knee_min_deg}, {"max_waist_drop", gait.max_waist_drop},
            {"time_constant", 1 / gait.omega()}}}};
}

}  // namespace footlab::planners::robot
