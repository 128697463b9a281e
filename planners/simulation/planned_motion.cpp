#include "planners/simulation/planned_motion.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "support/csv_read.hpp"
#include "support/error.hpp"

namespace footlab::planners::simulation {

PlannedMotion read_planned_motion(const std::filesystem::path& path, const robot::Robot& robot) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot read the file");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string(), "empty file (expected the TRAJ.csv header)");
  if (!line.empty() && line.back() == '\r') line.pop_back();
  std::map<std::string, std::size_t> column;
  const std::vector<std::string> header = support::split_csv_line(line);
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto required = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) throw InputError(path.string() + ": line 1", "no column \"" + name + "\" (TRAJ.csv of wpg sequence)");
    return it->second;
  };
  const std::size_t t_col = required("t"), cx = required("com_x"), cy = required("com_y"), zx = required("zmp_x"),
                    zy = required("zmp_y"), yaw = required("waist_theta");
  std::array<std::size_t, robot::kJoints> q_col{};
  for (int j = 0; j < robot::kJoints; ++j) {
    std::string name = "q";  // appended, not "q" + ...: GCC 12 warns (-Wrestrict) on the latter
    name += std::to_string(j);
    q_col[j] = required(name);
  }
  std::optional<std::array<std::size_t, 3>> waist_col;
  if (column.count("waist_x") || column.count("waist_y") || column.count("waist_z"))
    waist_col = std::array<std::size_t, 3>{required("waist_x"), required("waist_y"), required("waist_z")};

  PlannedMotion motion;
  for (int line_no = 2; std::getline(in, line); ++line_no) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = support::split_csv_line(line);
    const std::string row = path.string() + ": line " + std::to_string(line_no);
    if (cells.size() != header.size())
      throw InputError(row, std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    auto cell = [&](std::size_t c) { return support::parse_csv_number(cells[c], row + ", column " + header[c]); };
    PlannedSample s;
    s.t = cell(t_col);
    if (!motion.samples.empty() && !(s.t > motion.samples.back().t)) throw InputError(row + ", column t", "times must increase");
    if (waist_col) {
      s.waist = robot::yaw_pose(cell((*waist_col)[0]), cell((*waist_col)[1]), cell((*waist_col)[2]), cell(yaw));
    } else {
      wpg::State state;
      state.com = {cell(cx), cell(cy)};
      state.waist_yaw = cell(yaw);
      state.waist_z = robot.gait.waist_height;  // files without waist columns kept the waist at its height
      s.waist = wpg::waist_pose(robot, state);
    }
    for (int j = 0; j < robot::kJoints; ++j) s.q[j] = cell(q_col[j]);
    s.zmp = {cell(zx), cell(zy)};
    motion.samples.push_back(s);
  }
  if (motion.samples.size() < 2) throw InputError(path.string(), "fewer than 2 samples");
  return motion;
}

PlannedMotion planned_motion(const robot::Robot& robot, const std::vector<wpg::Sample>& samples,
                             const robot::Pose& frame) {
  PlannedMotion m;
  for (const wpg::Sample& s : samples) {
    const Eigen::Vector3d zmp = frame.apply(Eigen::Vector3d(s.state.zmp.x(), s.state.zmp.y(), 0));
    m.samples.push_back({s.t, frame * wpg::waist_pose(robot, s.state), s.q, zmp.head<2>()});
  }
  return m;
}

PlannedMotion standing_motion(const PlannedSample& at, double duration, double dt) {
  PlannedMotion m;
  const long n = std::lround(duration / dt);
  for (long i = 0; i <= n; ++i) {
    PlannedSample s = at;
    s.t = at.t + static_cast<double>(i) * dt;
    m.samples.push_back(s);
  }
  return m;
}

}  // namespace footlab::planners::simulation
