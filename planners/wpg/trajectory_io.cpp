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
  root.expect_keys({"first_support", "steps"});
  StepsFile f;
  const std::string side = root["first_support"].as_string();
  if (side == "left") f.first_support = Side::left;
  else if (side == "right") f.first_support = Side::right;
  else root["first_support"].fail("expected \"left\" or \"right\"");
  const support::JsonField steps = root["steps"];
  const std::size_t n = steps.expect_array(1);
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField s = steps[i];
    if (s.expect_array(3) != 3) s.fail("expected [x, y, theta_deg]");
    const double theta = s[2].as_double();
    if (!(theta > -180 && theta < 180)) s[2].fail("theta_deg must lie in (-180, 180)");
    f.steps.push_back({s[0].as_double(), s[1].as_double(), theta * kDeg});
  }
  return f;
}

std::vector<std::string> trajectory_columns() {
  std::vector<std::string> c = {"t",    "com_x", "com_y", "com_z", "zmp_x",    "zmp_y",   "lf_x", "lf_y",
                                "lf_z", "lf_theta", "rf_x", "rf_y", "rf_z", "rf_theta", "waist_theta"};
  for (int i = 0; i < robot::kJoints; ++i) {
    char name[8];
    std::snprintf(name, sizeof name, "q%d", i);
    c.emplace_back(name);
  }
  return c;
}

void write_trajectory_csv(const std::filesystem::path& path, const robot::Robot& robot,
                          const std::vector<Sample>& samples) {
  support::CsvTable table(trajectory_columns());
  for (const Sample& s : samples) table.add_row(trajectory_row(robot, s));
  table.write(path);
}

std::vector<support::CsvTable::Cell> trajectory_row(const robot::Robot& robot, const Sample& s) {
  const State& x = s.state;
  const Eigen::Vector4d& lf = x.foot[static_cast<int>(Side::left)];
  const Eigen::Vector4d& rf = x.foot[static_cast<int>(Side::right)];
  std::vector<support::CsvTable::Cell> row = {s.t,   x.com.x(), x.com.y(), robot.gait.z_c, x.zmp.x(), x.zmp.y(),
                                              lf[0], lf[1],     lf[2],     lf[3],          rf[0],     rf[1],
                                              rf[2], rf[3],     x.waist_yaw};
  for (double q : s.q) row.emplace_back(q);
  return row;
}

support::Json trajectory_json(const robot::Robot& robot, const StepsFile& steps, const Sequence& seq,
                              bool smoothed, std::size_t samples, bool all_reachable) {
  support::Json step_list = support::Json::array();
  for (const Placement& p : steps.steps) step_list.push_back({p.x, p.y, p.yaw / kDeg});
  const robot::GaitParameters& G = robot.gait;
  double raw = 0;
  for (std::size_t k = 0; k < seq.size(); ++k) raw += seq.half_step(k).duration();
  return {{"z_c", G.z_c},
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
}

}  // namespace footlab::planners::wpg
