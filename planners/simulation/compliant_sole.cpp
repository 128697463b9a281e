#include "planners/simulation/compliant_sole.hpp"

#include <cmath>
#include <numbers>

namespace footlab::planners::simulation {

namespace {

// Trapezoidal weights of n points over [0, 1], edges included.
std::vector<double> trapezoid(int n) {
  std::vector<double> w(static_cast<std::size_t>(n), 1.0 / (n - 1));
  w.front() /= 2, w.back() /= 2;
  return w;
}

double yaw_of(const Eigen::Matrix3d& R) { return std::atan2(R(1, 0), R(0, 0)); }

}  // namespace

SoleGrid sole_grid(const robot::Box& b, const SoleCompliance& c) {
  SoleGrid g;
  const std::vector<double> wx = trapezoid(c.grid_x), wy = trapezoid(c.grid_y);
  const double bottom = b.centre.z() - b.size.z() / 2;
  for (int i = 0; i < c.grid_x; ++i)
    for (int j = 0; j < c.grid_y; ++j) {
      const double x = b.centre.x() + b.size.x() * (static_cast<double>(i) / (c.grid_x - 1) - 0.5);
      const double y = b.centre.y() + b.size.y() * (static_cast<double>(j) / (c.grid_y - 1) - 0.5);
      g.point.emplace_back(x, y, bottom);
      g.weight.push_back(wx[static_cast<std::size_t>(i)] * wy[static_cast<std::size_t>(j)]);
    }
  for (std::size_t i = 0; i < g.point.size(); ++i) g.polar += g.weight[i] * (g.point[i] - b.centre).head<2>().squaredNorm();
  return g;
}

Eigen::Vector2d sole_tilt_stiffness(const robot::Box& b, const SoleCompliance& c) {
  const SoleGrid g = sole_grid(b, c);
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < g.point.size(); ++i) {
    const Eigen::Vector3d d = g.point[i] - b.centre;
    k += c.stiffness * g.weight[i] * Eigen::Vector2d(d.y() * d.y(), d.x() * d.x());
  }
  return k;
}

SoleForces sole_forces(const SoleGrid& grid, const SoleCompliance& c, double friction, const robot::Pose& foot,
                       const Eigen::Vector3d& v, const Eigen::Vector3d& w, SoleContactState& state) {
  SoleForces f;
  Eigen::Vector3d pressed = Eigen::Vector3d::Zero();  // sum of f_i p_i (world)
  for (std::size_t i = 0; i < grid.point.size(); ++i) {
    const Eigen::Vector3d p = foot.apply(grid.point[i]);
    if (p.z() >= 0) continue;
    // Each spring-damper pushes, never pulls: sum k w_i (-z) - c w_i dz/dt, at least 0.
    // The layer compresses up to its thickness; below, the foot's rigid box meets the floor.
    const double vz = (v + w.cross(p - foot.p)).z();
    const double fz = std::max(0.0, grid.weight[i] * (c.stiffness * std::min(-p.z(), c.thickness) - c.damping * vz));
    if (fz == 0) continue;
    f.points.push_back({grid.point[i], Eigen::Vector3d(0, 0, fz)});
    f.force.z() += fz;
    pressed += fz * p;
    ++f.contacts;
  }
  if (f.force.z() <= 0) {
    state.touching = false;
    return f;
  }
  const Eigen::Vector3d centre = pressed / f.force.z();  // on the sole's face, below the floor by the compression
  f.cop = centre.head<2>();
  // Friction: a spring-damper from the foot's origin to its anchor, and about the vertical, the
  // layer's polar moment of area per area (L^2 + W^2) / 12 times the tangential stiffness; when
  // it asks for more than Coulomb's mu N (the torque: mu N times the mean lever of the pressure
  // about its centre), the foot slides and the anchor follows.
  const double yaw = yaw_of(foot.R);
  if (!state.touching) state = {true, foot.p.head<2>(), yaw};
  Eigen::Vector2d ft = -c.tangential_stiffness * (foot.p.head<2>() - state.anchor) - c.tangential_damping * v.head<2>();
  const double limit = friction * f.force.z();
  if (ft.norm() > limit) {
    ft *= limit / ft.norm();
    state.anchor = foot.p.head<2>() + ft / c.tangential_stiffness;
  }
  double lever = 0;
  for (const SoleForces::Point& p : f.points) lever += p.force.z() * (foot.apply(p.local) - centre).head<2>().norm();
  lever /= f.force.z();
  const double yaw_stiffness = c.tangential_stiffness * grid.polar, yaw_damping = c.tangential_damping * grid.polar;
  const double twist = std::remainder(yaw - state.anchor_yaw, 2 * std::numbers::pi);
  double tz = -yaw_stiffness * twist - yaw_damping * w.z();
  f.yaw_limit = limit * lever;
  if (std::abs(tz) > f.yaw_limit) {
    tz = std::copysign(f.yaw_limit, tz);
    state.anchor_yaw = yaw + tz / yaw_stiffness;
  }
  f.points.push_back({foot.R.transpose() * (centre - foot.p), Eigen::Vector3d(ft.x(), ft.y(), 0)});
  f.torque = Eigen::Vector3d(0, 0, tz);
  f.force.head<2>() = ft;
  return f;
}

}  // namespace footlab::planners::simulation
