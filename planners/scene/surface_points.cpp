#include "planners/scene/surface_points.hpp"

#include <cmath>
#include <numbers>

#include "support/error.hpp"

namespace footlab::planners::scene {

std::vector<Eigen::Vector3d> box_surface_points(const Box& box, double spacing) {
  ensure(spacing > 0, "box_surface_points: spacing must be positive");
  int n[3];
  for (int k = 0; k < 3; ++k) n[k] = static_cast<int>(std::ceil(box.size[k] / spacing - 1e-12));
  for (int& v : n) v = std::max(v, 1);
  const double yaw = box.yaw_deg * std::numbers::pi / 180, c = std::cos(yaw), s = std::sin(yaw);
  const bool on_floor = box.bottom() <= 0;
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i <= n[0]; ++i)
    for (int j = 0; j <= n[1]; ++j)
      for (int k = 0; k <= n[2]; ++k) {
        const bool surface = i == 0 || i == n[0] || j == 0 || j == n[1] || k == 0 || k == n[2];
        const bool hidden_bottom = on_floor && k == 0 && i > 0 && i < n[0] && j > 0 && j < n[1];
        if (!surface || hidden_bottom) continue;
        const double lx = box.size.x() * (double(i) / n[0] - 0.5), ly = box.size.y() * (double(j) / n[1] - 0.5);
        const double lz = box.size.z() * (double(k) / n[2] - 0.5);
        points.emplace_back(box.centre.x() + c * lx - s * ly, box.centre.y() + s * lx + c * ly, box.centre.z() + lz);
      }
  return points;
}

std::vector<Eigen::Vector3d> surface_points(const Scene& scene, double spacing) {
  std::vector<Eigen::Vector3d> all;
  for (const Box& b : scene.boxes) {
    const auto p = box_surface_points(b, spacing);
    all.insert(all.end(), p.begin(), p.end());
  }
  return all;
}

}  // namespace footlab::planners::scene
