// footlab.bounds: the sensitivity bounds of §4.3, Theorem 4.3.1 (the leg bound B(||dL||, |dθ|))
// and Theorem 4.3.2 (eq. 4.55, the Hausdorff distance of two half-steps' swept volumes),
// vectorised over NumPy arrays (one C++ loop, without the GIL), or one answer as the CLI's
// `footlab bounds leg|hausdorff --json` document.
#include <cmath>
#include <limits>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bounds/bound_json.hpp"
#include "bounds/parameters.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "support/error.hpp"

namespace footlab::python {

namespace {

using Values = py::array_t<double, py::array::c_style | py::array::forcecast>;

// The §4.3.5 standard values with the overrides of `params` ({name: value}, as --param name=value).
bounds::Parameters parameters_of(py::handle params) {
  std::vector<std::string> overrides;
  if (!params.is_none()) {
    if (!py::isinstance<py::dict>(params)) throw InputError("--param", "expected a dict {name: value}");
    for (auto [name, value] : params.cast<py::dict>()) {
      if (!py::isinstance<py::str>(name)) throw InputError("--param", "a parameter's name is not a string");
      const double v = py::cast<double>(value);
      overrides.push_back(name.cast<std::string>() + "=" + py::repr(py::float_(v)).cast<std::string>());
    }
  }
  return bounds::parse_parameters(overrides, "--param");
}

// The arguments broadcast to one shape (NumPy's rules), checked element by element as the CLI
// checks its flags, and f(a, b[, c]) at every element into a float64 array of that shape (a float
// for scalars). NaN where an assumption of the proof fails.
template <std::size_t N, class F>
py::object map_bounds(const std::array<py::handle, N>& args, const std::array<const char*, N>& flags,
                      const std::array<bool, N>& non_negative, F f) {
  py::module_ np = py::module_::import("numpy");
  py::tuple given(N);
  for (std::size_t k = 0; k < N; ++k) given[k] = np.attr("asarray")(args[k], "float64");
  const py::tuple broadcast = np.attr("broadcast_arrays")(*given);
  std::array<Values, N> in;
  for (std::size_t k = 0; k < N; ++k) in[k] = Values::ensure(np.attr("ascontiguousarray")(broadcast[k], "float64"));
  const py::ssize_t n = in[0].size();
  std::vector<py::ssize_t> shape(in[0].shape(), in[0].shape() + in[0].ndim());
  py::array_t<double> out(shape);
  double* y = out.mutable_data();
  std::array<const double*, N> x;
  for (std::size_t k = 0; k < N; ++k) x[k] = in[k].data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < N; ++k) bounds::require_finite(x[k][i], flags[k], non_negative[k]);
    for (py::ssize_t i = 0; i < n; ++i) {
      std::array<double, N> v;
      for (std::size_t k = 0; k < N; ++k) v[k] = x[k][i];
      y[i] = f(v);
    }
  }
  if (out.ndim() == 0) return py::float_(y[0]);
  return out;
}

double scalar(py::handle value, const char* flag) {
  if (!py::isinstance<py::float_>(value) && !py::isinstance<py::int_>(value) && !py::hasattr(value, "__float__"))
    throw InputError(flag, "expected a number");
  return py::cast<double>(value);
}

}  // namespace

void bind_bounds(py::module_& m) {
  m.def("leg", [](py::handle dL, py::handle dtheta, const std::string& variant, py::handle params) {
          const bounds::Parameters p = parameters_of(params);
          const bounds::LegBoundModel model(p, bounds::parse_variant(variant, "--variant"));
          return map_bounds<2>({dL, dtheta}, {"--dL", "--dtheta"}, {true, false}, [&](const std::array<double, 2>& v) {
            const bounds::LegBound b = bounds::leg_bound(model, v[0], v[1]);
            return b.valid ? b.bound : std::numeric_limits<double>::quiet_NaN();
          });
        },
        py::arg("dL"), py::arg("dtheta"), py::kw_only(), py::arg("variant") = "proof", py::arg("params") = py::none(),
        "Theorem 4.3.1's bound B(||dL||, |dtheta|) (m) at every element of dL (m) and dtheta (rad), broadcast as "
        "NumPy does; NaN where an assumption of the proof fails. As `footlab bounds leg`");

  m.def("leg_report", [](py::handle dL, py::handle dtheta, const std::string& variant, py::handle params) {
          const double l = scalar(dL, "--dL"), t = scalar(dtheta, "--dtheta");
          bounds::require_finite(l, "--dL", true);
          bounds::require_finite(t, "--dtheta", false);
          const bounds::Parameters p = parameters_of(params);
          const bounds::Variant v = bounds::parse_variant(variant, "--variant");
          return to_python(bounds::leg_answer_json(bounds::leg_bound(p, v, l, t), p, v, l, t));
        },
        py::arg("dL"), py::arg("dtheta"), py::kw_only(), py::arg("variant") = "proof", py::arg("params") = py::none(),
        "One leg bound with its terms and angle bounds: the document of `footlab bounds leg --json`");

  m.def("hausdorff", [](py::handle dx, py::handle dy, py::handle dtheta, const std::string& variant, py::handle params) {
          const bounds::Parameters p = parameters_of(params);
          const bounds::LegBoundModel model(p, bounds::parse_variant(variant, "--variant"));
          return map_bounds<3>({dx, dy, dtheta}, {"--dx", "--dy", "--dtheta"}, {false, false, false},
                               [&](const std::array<double, 3>& v) {
                                 const bounds::HausdorffBound h = bounds::hausdorff_bound(model, v[0], v[1], v[2]);
                                 return h.valid() ? h.bound : std::numeric_limits<double>::quiet_NaN();
                               });
        },
        py::arg("dx"), py::arg("dy"), py::arg("dtheta"), py::kw_only(), py::arg("variant") = "proof",
        py::arg("params") = py::none(),
        "Theorem 4.3.2's bound (eq. 4.55, m) on the Hausdorff distance between the swept volumes of half-steps whose "
        "inputs differ by (dx, dy, dtheta), at every element (broadcast); NaN where an assumption fails. As "
        "`footlab bounds hausdorff`");

  m.def("hausdorff_report", [](py::handle dx, py::handle dy, py::handle dtheta, const std::string& variant,
                               py::handle params) {
          const double x = scalar(dx, "--dx"), y = scalar(dy, "--dy"), t = scalar(dtheta, "--dtheta");
          bounds::require_finite(x, "--dx", false);
          bounds::require_finite(y, "--dy", false);
          bounds::require_finite(t, "--dtheta", false);
          const bounds::Parameters p = parameters_of(params);
          const bounds::Variant v = bounds::parse_variant(variant, "--variant");
          const bounds::HausdorffBound h = bounds::hausdorff_bound(bounds::LegBoundModel(p, v), x, y, t);
          return to_python(bounds::hausdorff_answer_json(h, p, v, x, y, t));
        },
        py::arg("dx"), py::arg("dy"), py::arg("dtheta"), py::kw_only(), py::arg("variant") = "proof",
        py::arg("params") = py::none(),
        "One Theorem 4.3.2 bound with its parts: the document of `footlab bounds hausdorff --json`");
}

}  // namespace footlab::python
