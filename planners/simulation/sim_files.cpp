#include "planners/simulation/sim_files.hpp"

#include <algorithm>
#include <cmath>

#include "support/csv.hpp"

namespace footlab::planners::simulation {

namespace {

using Cell = support::CsvTable::Cell;

// Roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Vector3d roll_pitch_yaw(const Eigen::Matrix3d& R) {
  return {std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)), std::atan2(R(1, 0), R(0, 0))};
}

Cell optional_cell(const std::optional<Eigen::Vector2d>& v, int i) {
  if (!v) return std::string();
  return (*v)[i];
}

}  // namespace

std::vector<std::string> simulation_columns() {
  std::vector<std::string> c = {"t", "waist_x", "waist_y", "waist_z", "waist_roll", "waist_pitch", "waist_yaw"};
  for (const char* foot : {"rf", "lf"})
    for (const char* field : {"_fx", "_fy", "_fz", "_cop_x", "_cop_y", "_contacts"}) c.push_back(std::string(foot) + field);
  for (const char* name : {"zmp_x", "zmp_y", "planned_zmp_x", "planned_zmp_y", "other_contacts", "max_joint_error"})
    c.emplace_back(name);
  for (const char* foot : {"rf", "lf"})
    for (const char* field : {"_ankle_pitch_correction", "_ankle_roll_correction"}) c.push_back(std::string(foot) + field);
  for (const char* foot : {"rf", "lf"})
    for (const char* field : {"_x", "_y", "_z", "_yaw"}) c.push_back(std::string(foot) + field);
  for (const char* foot : {"rf", "lf"})
    for (const char* field : {"_yaw_moment", "_yaw_moment_limit"}) c.push_back(std::string(foot) + field);
  return c;
}

void write_simulation_csv(const std::filesystem::path& path, const SimulationTrace& trace) {
  support::CsvTable table(simulation_columns());
  for (const SimulatedSample& s : trace.samples) {
    const Eigen::Vector3d rpy = roll_pitch_yaw(s.waist.R);
    std::vector<Cell> row = {s.t, s.waist.p.x(), s.waist.p.y(), s.waist.p.z(), rpy.x(), rpy.y(), rpy.z()};
    for (int side : {static_cast<int>(robot::Side::right), static_cast<int>(robot::Side::left)}) {
      const FootRecord& f = s.foot[side];
      row.insert(row.end(), {f.force.x(), f.force.y(), f.force.z()});
      if (f.force.z() > 0) row.insert(row.end(), {f.cop.x(), f.cop.y()});
      else row.insert(row.end(), {std::string(), std::string()});
      row.emplace_back(static_cast<long long>(f.contacts));
    }
    row.insert(row.end(), {optional_cell(s.zmp, 0), optional_cell(s.zmp, 1), optional_cell(s.planned_zmp, 0),
                           optional_cell(s.planned_zmp, 1)});
    row.emplace_back(static_cast<long long>(s.other_contacts));
    double error = 0;
    for (int j = 0; j < robot::kJoints; ++j) error = std::max(error, std::abs(s.q[j] - s.q_ref[j]));
    row.emplace_back(error);
    for (int side : {static_cast<int>(robot::Side::right), static_cast<int>(robot::Side::left)})
      row.insert(row.end(), {s.ankle_correction[side].x(), s.ankle_correction[side].y()});
    for (int side : {static_cast<int>(robot::Side::right), static_cast<int>(robot::Side::left)}) {
      const robot::Pose& sole = s.foot[side].sole;
      row.insert(row.end(), {sole.p.x(), sole.p.y(), sole.p.z(), roll_pitch_yaw(sole.R).z()});
    }
    for (int side : {static_cast<int>(robot::Side::right), static_cast<int>(robot::Side::left)})
      row.insert(row.end(), {s.foot[side].yaw_moment, s.foot[side].yaw_moment_limit});
    table.add_row(std::move(row));
  }
  table.write(path);
}

support::Json simulation_json(const SimulationModel& model, const SimulationOptions& options,
                              const SimulationTrace& trace, const SimulationVerdict& verdict, const Thresholds& th) {
  support::Json contacts = support::Json::array();
  for (const ObstacleContact& c : trace.obstacle_contacts)
    contacts.push_back({{"t", c.t}, {"link", body_name(c.link)}, {"with", body_name(c.other)}});
  support::Json doc = verdict_json(verdict, th);
  doc["contact_events"] = contacts;
  doc["model"] = model.to_json();
  doc["model"]["total_mass_kg"] = trace.total_mass;
  doc["friction"] = options.friction;
  doc["collision_detector"] = to_string(options.detector);
  doc["soles"] = options.rigid_soles ? "rigid" : "compliant";
  doc["controller"] = options.open_loop ? "open loop" : "stabilized";
  doc["simulated_s"] = trace.simulated_seconds;
  doc["steps"] = trace.steps;
  doc["samples"] = trace.samples.size();
  return doc;
}

}  // namespace footlab::planners::simulation
