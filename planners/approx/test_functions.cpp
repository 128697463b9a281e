#include "planners/approx/test_functions.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>

#include "planners/approx/swept_cube.hpp"
#include "support/error.hpp"

namespace footlab::planners::approx {

namespace {

Box cube(std::size_t m) { return Box{std::vector<double>(m, -1.0), std::vector<double>(m, 1.0)}; }

double norm(const double* x, std::size_t m) {
  double s = 0;
  for (std::size_t i = 0; i < m; ++i) s += x[i] * x[i];
  return std::sqrt(s);
}

std::vector<TestFunction> make() {
  std::vector<TestFunction> out;
  out.push_back({"ball-2d", "0.6 - |x| on [-1,1]^2", cube(2), [](const double* x) { return 0.6 - norm(x, 2); }});
  out.push_back({"annulus-2d", "0.04 - ||x| - 0.6| on [-1,1]^2 (a ring of width 0.08)", cube(2),
                 [](const double* x) { return 0.04 - std::abs(norm(x, 2) - 0.6); }});
  out.push_back({"cube-3d", "0.5 - |Rx|_inf on [-1,1]^3, R turning 30 deg about z and 20 deg about x", cube(3),
                 [](const double* x) {
                   const double a = 30 * std::numbers::pi / 180, b = 20 * std::numbers::pi / 180;
                   const double y0 = std::cos(a) * x[0] - std::sin(a) * x[1];
                   const double y1 = std::sin(a) * x[0] + std::cos(a) * x[1];
                   const double z1 = std::cos(b) * y1 - std::sin(b) * x[2];
                   const double z2 = std::sin(b) * y1 + std::cos(b) * x[2];
                   return 0.5 - std::max({std::abs(y0), std::abs(z1), std::abs(z2)});
                 }});
  auto swept = std::make_shared<SweptCube>(SweptCube::figure_3_3());
  out.push_back({"swept-cube-3d", "Fig. 3.3: min_i dist(x, c_i) - 0.05 for a cube swept along 201 poses", cube(3),
                 [swept](const double* x) { return (*swept)(x); }, 0.75});
  out.push_back({"components-4d", "max of three disjoint balls of radius 0.4 on [-1,1]^4 (three components)", cube(4),
                 [](const double* x) {
                   static constexpr std::array<std::array<double, 4>, 3> c{
                       {{-0.5, -0.5, 0, 0}, {0.5, 0.3, -0.2, 0.4}, {0.1, 0.5, 0.5, -0.5}}};
                   double best = -1e300;
                   for (const auto& ci : c) {
                     double d[4];
                     for (int i = 0; i < 4; ++i) d[i] = x[i] - ci[i];
                     best = std::max(best, 0.4 - norm(d, 4));
                   }
                   return best;
                 }});
  out.push_back({"ball-6d", "0.9 - |x| on [-1,1]^6", cube(6), [](const double* x) { return 0.9 - norm(x, 6); }});
  return out;
}

}  // namespace

const std::vector<TestFunction>& test_functions() {
  static const std::vector<TestFunction> all = make();
  return all;
}

const TestFunction& test_function(const std::string& name, const std::string& where) {
  for (const auto& t : test_functions())
    if (t.name == name) return t;
  std::string names;
  for (const auto& t : test_functions()) names += (names.empty() ? "" : ", ") + t.name;
  throw InputError(where, "unknown built-in function '@" + name + "' (known: " + names + ")");
}

}  // namespace footlab::planners::approx
