// footlab.approx: compiled approximations (FEAS.bin of `footlab feasibility build`, the files of
// `footlab approx build`, docs/formats-approx.md) and swept volumes (SWEPT.bin,
// docs/formats-swept.md), evaluated on an (N, d) array in one call: one C++ loop over the rows,
// without the GIL.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "experiments/planner_flags.hpp"
#include "planners/approx/format.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "support/cpu_time.hpp"
#include "support/error.hpp"

namespace footlab::python {

namespace approx = planners::approx;
namespace discrete = planners::discrete;
using planners::robot::Side;

namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;

// An (N, d) array (or one point of d coordinates) -> its row count; InputError naming `where`.
std::size_t rows_of(const Points& points, std::size_t d, const std::string& where) {
  const bool one = points.ndim() == 1;
  if (!(one || points.ndim() == 2) || static_cast<std::size_t>(points.shape(points.ndim() - 1)) != d)
    throw InputError(where, "expected an (N, " + std::to_string(d) + ") array of points");
  return one ? 1 : static_cast<std::size_t>(points.shape(0));
}

// f(row pointer) for every row, into a float64 array of N values (or a scalar for one point).
template <class F>
py::object map_rows(const Points& points, std::size_t d, const std::string& where, F f) {
  const std::size_t n = rows_of(points, d, where);
  py::array_t<double> out(static_cast<py::ssize_t>(n));
  const double* x = points.data();
  double* y = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) y[i] = f(x + i * d);
  }
  if (points.ndim() == 1) return py::float_(y[0]);
  return out;
}

}  // namespace

void bind_approx(py::module_& m) {
  py::class_<approx::CompiledApproximation>(m, "Approximation",
                                            "A compiled approximation (FEAS.bin, or a file of `footlab approx build`)")
      .def(py::init([](py::handle path) { return approx::load(to_path(path)); }), py::arg("path"))
      .def_property_readonly("dimension", &approx::CompiledApproximation::dimension)
      .def_property_readonly("leaves", [](const approx::CompiledApproximation& c) { return c.data().leaf_count(); })
      .def_property_readonly("depth", &approx::CompiledApproximation::depth)
      .def("evaluate", [](const approx::CompiledApproximation& c, const Points& points) {
             return map_rows(points, c.dimension(), "points", [&](const double* x) { return c.evaluate(x); });
           }, py::arg("points"),
           "The approximation at every row of an (N, d) array, as `footlab approx eval` (a float for one point)")
      .def("__call__", [](const approx::CompiledApproximation& c, const Points& points) {
             return map_rows(points, c.dimension(), "points", [&](const double* x) { return c.evaluate(x); });
           }, py::arg("points"))
      // The baseline of bench/python/approx_eval.py: the same per-point loop over a C++ vector,
      // timed in thread CPU time in C++ (no Python in the loop).
      .def("_loop_cpu_seconds", [](const approx::CompiledApproximation& c, const Points& points) {
             const std::size_t d = c.dimension(), n = rows_of(points, d, "points");
             const std::vector<double> x(points.data(), points.data() + n * d);
             std::vector<double> y(n);
             py::gil_scoped_release release;
             const double start = support::thread_cpu_ns();
             for (std::size_t i = 0; i < n; ++i) y[i] = c.evaluate(&x[i * d]);
             const double seconds = (support::thread_cpu_ns() - start) * 1e-9;
             volatile double sink = y.empty() ? 0 : y[n / 2];
             (void)sink;
             return seconds;
           });
  m.def("load", [](py::handle path) { return approx::load(to_path(path)); }, py::arg("path"),
        "An Approximation from its file (docs/formats-approx.md)");

  py::class_<discrete::SweptVolumes>(m, "SweptVolumes", "The swept-volume approximations V_z of SWEPT.bin (§5.1.2)")
      .def(py::init([](py::handle path) { return discrete::SweptVolumes::load(to_path(path)); }), py::arg("path"))
      .def("__len__", &discrete::SweptVolumes::size)
      .def("transition", [](const discrete::SweptVolumes& v, long long i, const std::string& support) {
             const auto t = v.transition(experiments::check_transition(v, i), experiments::parse_side(support));
             return py::make_tuple(t.x, t.y, t.yaw * 180 / 3.14159265358979323846);
           }, py::arg("index"), py::arg("support") = "left", "Transition i as (x, y, theta_deg) in the support foot's frame")
      .def("value", [](const discrete::SweptVolumes& v, long long i, const Points& points, const std::string& support) {
             const std::size_t k = experiments::check_transition(v, i);
             const Side side = experiments::parse_side(support);
             return map_rows(points, 3, "--points", [&](const double* p) { return v.value(k, Eigen::Vector3d(p), side); });
           }, py::arg("index"), py::arg("points"), py::arg("support") = "left",
           "V_z of transition i at every row of an (N, 3) array (> 0: outside), as `footlab swept query`");
}

}  // namespace footlab::python
