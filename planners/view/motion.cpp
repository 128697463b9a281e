#include "planners/view/motion.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <numbers>

#include "planners/scene/box_collision.hpp"
#include "support/csv_read.hpp"
#include "support/error.hpp"
#include "support/text.hpp"

namespace footlab::planners::view {

namespace {

constexpr double kDeg = std::numbers::pi / 180;

}  // namespace

robot::BodyFrames Motion::frames(const robot::Robot& robot, std::size_t i) const {
  const robot::BodyFrames f = robot::body_frames(robot, waist[i], q[i]);
  return start ? scene::to_world(*start, f) : f;
}

Eigen::Vector3d Motion::world_point(const Eigen::Vector3d& p) const {
  if (!start) return p;
  return robot::yaw_pose(start->x, start->y, 0, start->theta_deg * kDeg).apply(p);
}

Motion motion_of(const robot::Robot& robot, const std::vector<wpg::Sample>& samples,
                 std::optional<scene::Footprint> start) {
  Motion m;
  m.start = start;
  for (const wpg::Sample& s : samples) {
    m.t.push_back(s.t);
    m.waist.push_back(wpg::waist_pose(robot, s.state));
    m.q.push_back(s.q);
    m.com.push_back({s.state.com.x(), s.state.com.y(), robot.gait.z_c});
    m.zmp.push_back(s.state.zmp);
  }
  if (!samples.empty()) m.first_feet = samples.front().state.foot;
  return m;
}

Motion thinned(const Motion& motion, double dt) {
  Motion out;
  out.first_feet = motion.first_feet;
  out.start = motion.start;
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const bool last = i + 1 == motion.size();
    if (i > 0 && !last && motion.t[i] - out.t.back() < dt - 1e-9) continue;
    out.t.push_back(motion.t[i]);
    out.waist.push_back(motion.waist[i]);
    out.q.push_back(motion.q[i]);
    out.com.push_back(motion.com[i]);
    out.zmp.push_back(motion.zmp[i]);
  }
  return out;
}

Motion read_trajectory_csv(const robot::Robot& robot, const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), "cannot be read");
  std::string line;
  if (!std::getline(in, line)) throw InputError(path.string(), "empty (expected a header line)");
  const std::vector<std::string> header = support::split_csv_line(line);
  std::map<std::string, std::size_t> column;
  for (std::size_t i = 0; i < header.size(); ++i) column[header[i]] = i;
  auto index = [&](const std::string& name) {
    const auto it = column.find(name);
    if (it == column.end()) throw InputError(path.string() + ": header", "no column " + name);
    return it->second;
  };
  const std::size_t t = index("t"), com_x = index("com_x"), com_y = index("com_y"), com_z = index("com_z"),
                    zmp_x = index("zmp_x"), zmp_y = index("zmp_y"), yaw = index("waist_theta");
  std::array<std::array<std::size_t, 4>, 2> foot;
  for (Side side : {Side::right, Side::left}) {
    const std::string p = side == Side::left ? "lf_" : "rf_";
    foot[static_cast<int>(side)] = {index(p + "x"), index(p + "y"), index(p + "z"), index(p + "theta")};
  }
  std::array<std::size_t, robot::kJoints> q;
  for (int j = 0; j < robot::kJoints; ++j) q[j] = index(support::numbered("q", j));
  const bool has_waist = column.count("waist_x") && column.count("waist_y") && column.count("waist_z");
  const std::array<std::size_t, 3> waist = has_waist ? std::array{index("waist_x"), index("waist_y"), index("waist_z")}
                                                     : std::array<std::size_t, 3>{};

  Motion m;
  for (std::size_t row = 2; std::getline(in, line); ++row) {
    if (line.empty() || line == "\r") continue;
    const std::string where = path.string() + ": line " + std::to_string(row);
    const std::vector<std::string> cells = support::split_csv_line(line);
    if (cells.size() != header.size())
      throw InputError(where, std::to_string(cells.size()) + " cells, the header has " + std::to_string(header.size()));
    auto at = [&](std::size_t c) { return support::parse_csv_number(cells[c], where + ", column " + header[c]); };
    const double time = at(t);
    if (!m.t.empty() && !(time > m.t.back())) throw InputError(where + ", column t", "times must increase");
    m.t.push_back(time);
    wpg::State s;
    s.com = {at(com_x), at(com_y)};
    s.waist_yaw = at(yaw);
    m.waist.push_back(has_waist ? robot::yaw_pose(at(waist[0]), at(waist[1]), at(waist[2]), s.waist_yaw)
                                : wpg::waist_pose(robot, s));
    robot::JointVector angles;
    for (int j = 0; j < robot::kJoints; ++j) angles[j] = at(q[j]);
    m.q.push_back(angles);
    m.com.push_back({s.com.x(), s.com.y(), at(com_z)});
    m.zmp.push_back({at(zmp_x), at(zmp_y)});
    if (m.t.size() == 1)
      for (int side = 0; side < 2; ++side)
        for (int k = 0; k < 4; ++k) m.first_feet[side][k] = at(foot[side][k]);
  }
  if (m.t.empty()) throw InputError(path.string(), "no samples");
  return m;
}

void place_on_start(Motion& motion, const scene::Footprint& start, const std::string& where) {
  const Eigen::Vector4d& f = motion.first_feet[static_cast<int>(start.foot)];
  const double yaw_deg = f[3] / kDeg;
  const bool on_start = std::hypot(f[0] - start.x, f[1] - start.y) <= 1e-6 &&
                        std::abs(std::remainder(yaw_deg - start.theta_deg, 360.0)) <= 1e-6;
  const bool at_origin = std::hypot(f[0], f[1]) <= 1e-9 && std::abs(std::remainder(yaw_deg, 360.0)) <= 1e-9;
  if (on_start) return;  // the scene's frame (also when the start is the origin)
  if (!at_origin) {
    char text[320];
    std::snprintf(text, sizeof text,
                  "the motion's first %s foot is at (%.4f, %.4f, %.2f deg): neither on the start (%.4f, %.4f, %.2f deg) "
                  "nor at the origin of the start's frame",
                  robot::to_string(start.foot).c_str(), f[0], f[1], yaw_deg, start.x, start.y, start.theta_deg);
    throw InputError(where, text);
  }
  motion.start = start;
}

}  // namespace footlab::planners::view
