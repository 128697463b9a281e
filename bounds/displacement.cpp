#include "bounds/displacement.hpp"

#include <cmath>

namespace footlab::bounds {

using Eigen::Matrix3d;
using Eigen::Vector3d;

DisplacementSampler::DisplacementSampler(const Parameters& p, int sphere_points, int cylinder_rings, int ring_points)
    : params(p), spheres(leg_spheres(p)) {
  // Fibonacci lattice: nearly uniform directions.
  const double golden = kPi * (3 - std::sqrt(5.0));
  for (int i = 0; i < sphere_points; ++i) {
    const double z = 1 - 2 * (i + 0.5) / sphere_points;
    const double r = std::sqrt(1 - z * z);
    unit_sphere.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  auto cylinder = [&](double radius, std::vector<Vector3d>& out) {
    for (int k = 0; k <= cylinder_rings; ++k) {
      const double x = p.l * k / cylinder_rings;
      for (int j = 0; j < ring_points; ++j) {
        const double a = 2 * kPi * j / ring_points;
        out.emplace_back(x, radius * std::cos(a), radius * std::sin(a));
      }
    }
  };
  cylinder(p.r_T, thigh_cylinder);
  cylinder(p.r_C, calf_cylinder);
}

double point_displacement(const LegPoses& from, const LegPoses& to, Body body, const Vector3d& b) {
  return (to.of(body).apply(b) - from.of(body).apply(b)).norm();
}

namespace {

// The displacement of centre + v is ||d + M v|| with d the centre's displacement and
// M = R' - R. A convex function of v: maximised on the sphere ||v|| = r, where the step
// v <- r * normalize(grad) never decreases it (a conditional-gradient ascent).
double refine_on_sphere(const Vector3d& d, const Matrix3d& M, double r, Vector3d& v) {
  double best = (d + M * v).norm();
  for (int it = 0; it < 60; ++it) {
    const Vector3d g = M.transpose() * (d + M * v);
    if (g.norm() == 0) break;
    const Vector3d next = r * g.normalized();
    const double value = (d + M * next).norm();
    if (!(value > best)) break;
    best = value;
    v = next;
  }
  return best;
}

}  // namespace

Displacement largest_displacement(const DisplacementSampler& s, const LegPoses& from, const LegPoses& to) {
  Displacement out;
  for (int k = 0; k < 5; ++k) {
    const BodySphere& sphere = s.spheres[static_cast<size_t>(k)];
    const Pose& a = from.of(sphere.body);
    const Pose& b = to.of(sphere.body);
    const Vector3d d = b.apply(sphere.centre) - a.apply(sphere.centre);
    const Matrix3d M = b.R - a.R;
    double best = -1;
    Vector3d best_v = Vector3d::Zero();
    for (const Vector3d& u : s.unit_sphere) {
      const Vector3d v = sphere.radius * u;
      const double value = (d + M * v).norm();
      if (value > best) { best = value; best_v = v; }
    }
    best = refine_on_sphere(d, M, sphere.radius, best_v);
    out.per_sphere[static_cast<size_t>(k)] = best;
    if (best > out.largest) {
      out.largest = best;
      out.sphere = k;
      out.point = sphere.centre + best_v;
    }
  }
  for (const Vector3d& b : s.thigh_cylinder) out.cylinders = std::max(out.cylinders, point_displacement(from, to, Body::thigh, b));
  for (const Vector3d& b : s.calf_cylinder) out.cylinders = std::max(out.cylinders, point_displacement(from, to, Body::calf, b));
  if (out.cylinders > out.largest) {
    out.largest = out.cylinders;
    out.sphere = -1;
  }
  return out;
}

}  // namespace footlab::bounds
