#include "planners/discrete/swept_render.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/error.hpp"
#include "support/figure.hpp"

namespace footlab::planners::discrete {

namespace {

// An orthographic view: screen axes u, v and the direction towards the viewer.
struct View {
  const char* name;
  Eigen::Vector3d u, v, towards_viewer;
};
const View kViews[3] = {
    {"top (x right, y up)", {1, 0, 0}, {0, 1, 0}, {0, 0, 1}},
    {"side, from the right (x right, z up)", {1, 0, 0}, {0, 0, 1}, {0, -1, 0}},
    {"front (-y right, z up)", {0, -1, 0}, {0, 0, 1}, {1, 0, 0}},
};

support::Color height_colour(double z, double z_max, double shade) {
  const double t = std::clamp(z / std::max(z_max, 1e-9), 0.0, 1.0);  // blue at the floor, orange high up
  const double r = 0.2 + 0.75 * t, g = 0.45 + 0.2 * t, b = 0.9 - 0.7 * t;
  return {shade * r, shade * g, shade * b, 1};
}

std::vector<support::Point2> footprint(const wpg::Placement& foot, double length, double width, const View& view,
                                       support::Point2 offset) {
  std::vector<support::Point2> out;
  const double c = std::cos(foot.yaw), s = std::sin(foot.yaw);
  for (auto [a, b] : {std::pair{1, 1}, {-1, 1}, {-1, -1}, {1, -1}}) {
    const Eigen::Vector3d p(foot.x + c * a * length / 2 - s * b * width / 2, foot.y + s * a * length / 2 + c * b * width / 2, 0);
    out.push_back({offset.x + view.u.dot(p), offset.y + view.v.dot(p)});
  }
  return out;
}

}  // namespace

void render_swept_volumes(const SweptVolumes& volumes, const std::vector<std::size_t>& transitions,
                          const std::vector<approx::Mesh>& meshes, const robot::Robot& robot,
                          const std::filesystem::path& figure) {
  ensure(transitions.size() == meshes.size(), "render: one mesh per transition");
  // One scale for every panel: each cell is as large as the largest box seen in any view.
  double cell_w = 0, cell_h = 0, z_max = 0;
  for (std::size_t t : transitions) {
    const Box3& b = volumes.volume(t).box;
    const Eigen::Vector3d size = b.hi - b.lo;
    cell_w = std::max({cell_w, size.x(), size.y()});
    cell_h = std::max({cell_h, size.y(), size.z()});
    z_max = std::max(z_max, b.hi.z());
  }
  const double gap = 0.08, pitch_x = cell_w + gap, pitch_y = cell_h + 2.5 * gap;
  support::Scene scene;
  support::Style text;
  support::Style floor;
  floor.stroke = support::Color{0.45, 0.45, 0.45, 1};
  floor.line_width = 1.2;
  support::Style support_foot, landing_foot;
  support_foot.stroke = support::Color{0.1, 0.5, 0.1, 1};
  support_foot.line_width = 2;
  landing_foot.stroke = support::Color{0.7, 0.1, 0.1, 1};
  landing_foot.line_width = 2;
  landing_foot.dashed = true;
  for (std::size_t row = 0; row < transitions.size(); ++row) {
    const SweptVolume& vol = volumes.volume(transitions[row]);
    const approx::Mesh& mesh = meshes[row];
    char title[160];
    std::snprintf(title, sizeof title, "transition %zu: (x, y, theta) = (%.3f m, %.3f m, %.0f deg), %zu triangles",
                  transitions[row], vol.step.x, vol.step.y, vol.step.yaw * 180 / std::numbers::pi, mesh.triangles.size());
    const double top = -static_cast<double>(row) * pitch_y;
    scene.label({0, top + 0.4 * gap}, title, text, 13);
    for (int c = 0; c < 3; ++c) {
      const View& view = kViews[c];
      // Centre the box's projection in its cell.
      const Eigen::Vector3d mid = (vol.box.lo + vol.box.hi) / 2;
      const support::Point2 offset{c * pitch_x + cell_w / 2 - view.u.dot(mid), top - cell_h / 2 - view.v.dot(mid)};
      if (row == 0) scene.label({c * pitch_x, top + 1.2 * gap}, view.name, text, 12);
      std::vector<std::pair<double, std::size_t>> order;  // far first
      for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
        double depth = 0;
        for (int k : mesh.triangles[t]) depth += view.towards_viewer.dot(Eigen::Vector3d(mesh.vertices[k].data()));
        order.push_back({depth, t});
      }
      std::sort(order.begin(), order.end());
      if (c != 0) {
        const double u0 = std::min(view.u.dot(vol.box.lo), view.u.dot(vol.box.hi));
        const double u1 = std::max(view.u.dot(vol.box.lo), view.u.dot(vol.box.hi));
        scene.polyline({{offset.x + u0, offset.y}, {offset.x + u1, offset.y}}, floor);
      }
      const Eigen::Vector3d light = (view.towards_viewer + 0.4 * view.v + 0.2 * view.u).normalized();
      for (const auto& [depth, t] : order) {
        Eigen::Vector3d p[3];
        for (int k = 0; k < 3; ++k) p[k] = Eigen::Vector3d(mesh.vertices[mesh.triangles[t][k]].data());
        const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
        if (n.norm() == 0) continue;
        const double shade = 0.3 + 0.7 * std::abs(n.normalized().dot(light));
        support::Style st;
        st.fill = height_colour((p[0].z() + p[1].z() + p[2].z()) / 3, z_max, shade);
        st.stroke.reset();
        std::vector<support::Point2> tri;
        for (int k = 0; k < 3; ++k) tri.push_back({offset.x + view.u.dot(p[k]), offset.y + view.v.dot(p[k])});
        scene.polygon(std::move(tri), st);
      }
      if (c == 0) {  // over the volume, seen from above
        scene.polygon(footprint({0, 0, 0}, robot.legs.foot_length, robot.legs.foot_width, view, offset), support_foot);
        scene.polygon(footprint(vol.step, robot.legs.foot_length, robot.legs.foot_width, view, offset), landing_foot);
      }
    }
  }
  scene.set_view({-gap / 2, -static_cast<double>(transitions.size()) * pitch_y + gap},
                 {3 * pitch_x, 1.8 * gap});
  scene.set_title("swept volumes of the lower legs (zero level of V_z, margin " +
                  std::to_string(static_cast<int>(std::lround(volumes.margin() * 1000))) +
                  " mm); top view: support foot at the origin (green), landing foot (red, dashed)");
  scene.save(figure, 1400);
}

}  // namespace footlab::planners::discrete
