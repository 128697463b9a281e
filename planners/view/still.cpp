#include "planners/view/still.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

#include "support/figure.hpp"

namespace footlab::planners::view {

namespace {

struct Triangle {
  std::array<Eigen::Vector3d, 3> p;
  Rgba color;
  bool closed;  // of a closed body: seen from inside, it is hidden (back face)
};

struct Camera {
  Eigen::Vector3d towards_viewer, right, up;
  static Camera from(double azimuth, double elevation) {
    Camera c;
    c.towards_viewer = {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
    c.right = {-std::sin(azimuth), std::cos(azimuth), 0};
    c.up = c.towards_viewer.cross(c.right);
    return c;
  }
  support::Point2 project(const Eigen::Vector3d& p) const { return {p.dot(right), p.dot(up)}; }
};

void add_triangles(std::vector<Triangle>& out, const Mesh& m, const robot::Pose& pose, bool closed) {
  for (std::size_t k = 0; k + 2 < m.triangles.size(); k += 3) {
    Triangle t{{}, m.color, closed};
    for (int j = 0; j < 3; ++j) t.p[j] = pose.apply(m.positions[m.triangles[k + j]].cast<double>());
    out.push_back(t);
  }
}

void paint(support::Scene& figure, const Camera& camera, const Triangle& t) {
  const Eigen::Vector3d n = (t.p[1] - t.p[0]).cross(t.p[2] - t.p[0]);
  if (n.norm() == 0) return;
  const double facing = n.normalized().dot(camera.towards_viewer);
  if (t.closed && facing <= 0) return;
  const Eigen::Vector3d light = (camera.towards_viewer + Eigen::Vector3d(0, 0, 1.5) + 0.6 * camera.right).normalized();
  const double shade = 0.55 + 0.45 * std::abs(n.normalized().dot(light));
  const support::Color c{t.color.r * shade, t.color.g * shade, t.color.b * shade, t.color.a};
  figure.polygon({camera.project(t.p[0]), camera.project(t.p[1]), camera.project(t.p[2])}, {c, c, 0.4});
}

}  // namespace

std::size_t highest_swing_sample(const robot::Robot& robot, const Motion& motion) {
  std::vector<double> height(motion.size());
  for (std::size_t i = 0; i < motion.size(); ++i) {
    const robot::BodyFrames f = motion.frames(robot, i);
    height[i] = std::max(f.link[robot::left_foot].p.z(), f.link[robot::right_foot].p.z());
  }
  const double top = *std::max_element(height.begin(), height.end());
  const double middle = (motion.t.front() + motion.t.back()) / 2;
  std::size_t best = motion.size();
  for (std::size_t i = 0; i < motion.size(); ++i)
    if (height[i] >= top - 1e-3 && (best == motion.size() || std::abs(motion.t[i] - middle) < std::abs(motion.t[best] - middle)))
      best = i;
  return best;
}

void render_still(const std::filesystem::path& path, const robot::Robot& robot, const Motion& motion,
                  const SceneModel& scene, std::size_t sample, const std::string& title) {
  const robot::BodyFrames frames = motion.frames(robot, sample);
  // From the robot's right, a little to the front, 15 degrees above.
  const Eigen::Vector3d heading = frames.link[robot::waist].R.col(0);
  const double yaw = std::atan2(heading.y(), heading.x());
  const Camera camera = Camera::from(yaw - 70 * std::numbers::pi / 180, 15 * std::numbers::pi / 180);

  support::Scene figure;
  std::vector<Triangle> flat, raised;
  for (const Mesh& m : scene.meshes) {
    const bool on_floor = m.name == "floor" || m.name.rfind("hole", 0) == 0 || m.name.rfind("footprint", 0) == 0;
    add_triangles(on_floor ? flat : raised, m, {}, !on_floor);
  }
  for (const TimedGroup& g : scene.timed)
    if (g.shown_at(motion.t[sample]))
      for (const Mesh& m : g.meshes) add_triangles(raised, m, {}, true);
  // Boxes see-through, so that one in front does not hide the robot.
  for (Triangle& t : raised) t.color.a = std::min(t.color.a, 0.6f);
  for (int link = 0; link < robot::kLinks; ++link) add_triangles(raised, link_mesh(robot, link), frames.link[link], true);
  // The floor's layers in their order (floor, holes, soles), then the rest far to near.
  for (const Triangle& t : flat) paint(figure, camera, t);
  auto trace = [&](const Polyline& l, double width) {
    std::vector<support::Point2> points;
    for (const auto& p : l.points) points.push_back(camera.project(p.cast<double>()));
    support::Style style{support::Color{l.color.r, l.color.g, l.color.b, 1}, std::nullopt, width};
    if (points.size() >= 2) figure.polyline(points, style);
  };
  for (const Polyline& l : scene.lines)
    if (l.name == "ZMP") trace(l, 1.2);
  auto depth = [&](const Triangle& t) { return (t.p[0] + t.p[1] + t.p[2]).dot(camera.towards_viewer); };
  std::stable_sort(raised.begin(), raised.end(), [&](const Triangle& a, const Triangle& b) { return depth(a) < depth(b); });
  for (const Triangle& t : raised) paint(figure, camera, t);
  for (const Polyline& l : scene.lines)
    if (l.name != "ZMP") trace(l, 1.5);
  // The robot and 1.2 m around it.
  support::Point2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  for (const robot::Pose& f : frames.link) {
    const support::Point2 p = camera.project(f.p);
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)}, hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  figure.set_view({lo.x - 1.4, lo.y - 0.5}, {hi.x + 1.4, hi.y + 0.6});
  char text[64];
  std::snprintf(text, sizeof text, " (t = %.2f s)", motion.t[sample]);
  figure.set_title(title + text);
  figure.save(path, 900);
}

}  // namespace footlab::planners::view
