#include "planners/wpg/trajectory_io.hpp"

#include <cstdio>
#include <numbers>

#include "support/csv.hpp"
#include "support/files.hpp"

namespace footlab::planners::wpg {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

StepsFile read_steps_file(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  return steps_from_json(support::JsonField(doc, path.string()));
}

StepsFile steps_from_json(const support::JsonField& root) {
  root.expect_keys({"first_support", "steps", "final_swing_height"});
  StepsFile f;
  const std::string side = root["first_support"].as_string();
  if (side == "left") f.first_support = Side::left;
  else if (side == "right") f.first_support = Side::right;
  else root["first_support"].fail("expected \"left\" or \"right\"");
  const support::JsonField steps = root["steps"];
  const std::size_t n = steps.expect_array(1);
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField s = steps[i];
    const std::size_t m = s.expect_array(3);
    if (m != 3 && m != 4) s.fail("expected [x, y, theta_deg] or [x, y, theta_deg, swing_height]");
    const double theta = s[2].as_double();
    if (!(theta > -180 && theta < 180)) s[2].fail("theta_deg must lie in (-180, 180)");
    f.steps.push_back({s[0].as_double(), s[1].as_double(), theta * kDeg});
    if (m == 4) {
      const double h = s[3].as_double();
      if (!(h > 0)) s[3].fail("swing_height must be positive");
      if (f.swing_heights.size() != i) s.fail("either every step or none gives a swing height");
      f.swing_heights.push_back(h);
    } else if (!f.swing_heights.empty()) {
      s.fail("either every step or none gives a swing height");
    }
  }
  if (root.has("final_swing_height")) {
    const double h = root["final_swing_height"].as_double();
    if (!(h > 0)) root["final_swing_height"].fail("must be positive");
    if (f.swing_heights.empty()) root["final_swing_height"].fail("needs a swing height on every step");
    f.swing_heights.push_back(h);
  }
  return f;
}

std::vector<std::string> trajectory_columns() {
  std::vector<std::string> c = {"t",    "com_x", "com_y", "com_z", "zmp_x",    "zmp_y",   "lf_x", "lf_y",
                                "lf_z", "lf_theta", "rf_x", "rf_y", "rf_z", "rf_theta", "waist_x", "waist_y",
                                "waist_z", "waist_theta"};
  for (int i = 0; i < robot::kJoints; ++i) {
    char name[8];
    std::snprintf(name, sizeof name, "q%d", i);
    c.emplace_back(name);
  }
  return c;
}

void write_trajectory_csv(const std::filesystem::path& path, const robot::Robot& robot,
                          const std::vector<Sample>& samples, const Placement& frame) {
  support::CsvTable table(trajectory_columns());
  for (const Sample& s : samples) table.add_row(trajectory_row(robot, s, frame));
  table.write(path);
}

std::vector<support::CsvTable::Cell> trajectory_row(const robot::Robot& robot, const Sample& s, const Placement& frame) {
  const State& x = s.state;
  auto placed = [&](double px, double py, double yaw) { return compose(frame, {px, py, yaw}); };
  const Eigen::Vector4d& l = x.foot[static_cast<int>(Side::left)];
  const Eigen::Vector4d& r = x.foot[static_cast<int>(Side::right)];
  const Placement com = placed(x.com.x(), x.com.y(), 0), zmp = placed(x.zmp.x(), x.zmp.y(), 0);
  const Placement lf = placed(l[0], l[1], l[3]), rf = placed(r[0], r[1], r[3]);
  const Eigen::Vector3d waist = waist_pose(robot, x).p;  // where the IK put the floating base
  const Placement w = placed(waist.x(), waist.y(), x.waist_yaw);
  const double com_z = com_height(robot, x);
  std::vector<support::CsvTable::Cell> row = {s.t,  com.x, com.y, com_z, zmp.x, zmp.y, lf.x,      lf.y,
                                              l[2], lf.yaw, rf.x, rf.y, r[2],  rf.yaw, w.x,       w.y,
                                              waist.z(), w.yaw};
  for (double q : s.q) row.emplace_back(q);
  return row;
}

support::Json trajectory_json(const robot::Robot& robot, const StepsFile& steps, const Sequence& seq,
                              bool smoothed, std::size_t samples, bool all_reachable) {
  support::Json step_list = support::Json::array();
  for (std::size_t k = 0; k < steps.steps.size(); ++k) {
    const Placement& p = steps.steps[k];
    step_list.push_back({p.x, p.y, p.yaw / kDeg});
    if (!steps.swing_heights.empty()) step_list.back().push_back(steps.swing_heights[k]);
  }

  const robot::GaitParameters& G = robot.gait;
  double raw = 0;
  for (std::size_t k = 0; k < seq.size(); ++k) raw += seq.half_step(k).duration();
  support::Json doc = {{"z_c", G.z_c},
          {"g", G.g},
          {"T", G.T},
          {"t1", G.t1},
          {"t2", G.t2()},
          {"overlaps", seq.overlaps()},
          {"smoothed", smoothed},
          {"half_steps", seq.size()},
          {"duration_s", seq.duration()},
          {"raw_duration_s", raw},
          {"sample_dt", G.sample_dt},
          {"samples", samples},
          {"all_reachable", all_reachable},
          {"first_support", robot::to_string(steps.first_support)},
          {"steps", step_list},
          {"robot", robot.to_json()}};
  if (steps.swing_heights.size() > steps.steps.size()) doc["final_swing_height"] = steps.swing_heights.back();
  return doc;
}

}  // namespace footlab::planners::wpg
