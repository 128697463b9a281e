// footlab.wpg: the half-step walking pattern generator (Ch. 4.2), f_sigma (§3.1) and the
// transition model (§5.1.1), as `footlab wpg sequence|step|transitions`.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "experiments/planner_flags.hpp"
#include "experiments/wpg_reports.hpp"
#include "planners/robot/robot_model.hpp"
#include "planners/wpg/transition_model.hpp"
#include "python/bindings.hpp"
#include "python/release.hpp"
#include "python/wpg_types.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"

namespace footlab::python {

namespace robot = planners::robot;
namespace wpg = planners::wpg;

robot::Robot load_robot(py::handle path) {
  const std::filesystem::path file = path.is_none() ? robot::default_robot_path() : to_path(path);
  return without_gil([&] { return robot::load_robot(file); });
}

py::dict trajectory_dict(const robot::Robot& r, const std::vector<wpg::Sample>& samples, const support::Json& doc,
                         const wpg::Placement& frame) {
  py::dict out = to_python(doc);
  const std::vector<std::string> names = wpg::trajectory_columns();
  std::vector<py::array_t<double>> columns;
  std::vector<double*> data;
  for (std::size_t c = 0; c < names.size(); ++c) {
    columns.emplace_back(static_cast<py::ssize_t>(samples.size()));
    data.push_back(columns.back().mutable_data());
  }
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto row = wpg::trajectory_row(r, samples[i], frame);
      for (std::size_t c = 0; c < names.size(); ++c)
        data[c][i] = std::visit([](const auto& v) -> double {
          if constexpr (std::is_arithmetic_v<std::decay_t<decltype(v)>>) return static_cast<double>(v);
          else throw InternalError("a trajectory column is not a number");
        }, row[c]);
    }
  }
  for (std::size_t c = 0; c < names.size(); ++c) {
    ensure(!out.contains(names[c]), "TRAJ.json has a field named like the column " + names[c]);
    out[py::str(names[c])] = columns[c];
  }
  return out;
}

namespace {

wpg::StepsFile to_steps(py::handle steps, const std::string& first_support) {
  support::Json doc = {{"first_support", first_support}, {"steps", to_json(steps, "steps")}};
  return wpg::steps_from_json(support::JsonField(doc, "steps"));
}

}  // namespace

void bind_wpg(py::module_& m) {
  m.def("sequence", [](py::handle steps, const std::string& first_support, const std::string& generator, bool smooth,
                       bool thesis_form, double single_support, double double_support, py::handle robot) {
          experiments::SequenceOptions options;
          options.generator = generator;
          options.smooth = smooth;
          options.thesis_form = thesis_form;
          options.preview.timing.single_support = single_support;
          options.preview.timing.double_support = double_support;
          experiments::check_sequence_options(options);
          const robot::Robot r = load_robot(robot);
          const wpg::StepsFile file = is_path(steps) ? wpg::read_steps_file(to_path(steps))
                                      : py::isinstance<py::dict>(steps)
                                          ? wpg::steps_from_json(read_document(steps, "steps").root())
                                          : to_steps(steps, first_support);
          const experiments::SequenceReport report =
              without_gil([&] { return experiments::sequence_report(r, file, options); });
          return trajectory_dict(r, report.samples, report.doc);
        },
        py::arg("steps"), py::arg("first_support") = "left", py::kw_only(), py::arg("generator") = "halfstep",
        py::arg("smooth") = false, py::arg("thesis_form") = false,
        py::arg("single_support") = planners::preview::ExecutionTiming{}.single_support,
        py::arg("double_support") = planners::preview::ExecutionTiming{}.double_support, py::arg("robot") = py::none(),
        "A walk of transitions sampled at the gait's sample_dt, as `footlab wpg sequence`: steps an (N, 3) array of "
        "(x, y, theta_deg) (or (N, 4) with each swing's height), each in the support foot's frame (or a STEPS.json "
        "dict or path, then first_support is the file's); generator halfstep (raw, or smooth=True) or preview; returns "
        "TRAJ.json's fields and TRAJ.csv's columns as arrays");

  m.def("step", [](double x, double y, double theta_deg, const std::string& support, double sigma_zd, double sigma_vz,
                   py::handle robot) {
          const robot::Robot r = load_robot(robot);
          wpg::Margins margins;
          margins.zd = sigma_zd;
          margins.vz = sigma_vz;
          const robot::Side side = experiments::parse_side(support, "--support");
          const experiments::StepReport report =
              without_gil([&] { return experiments::step_report(r, side, x, y, theta_deg, margins); });
          return to_python(report.doc);
        },
        py::arg("x"), py::arg("y"), py::arg("theta_deg"), py::kw_only(), py::arg("support") = "left",
        py::arg("sigma_zd") = wpg::Margins{}.zd, py::arg("sigma_vz") = wpg::Margins{}.vz, py::arg("robot") = py::none(),
        "f_sigma (eq. 3.3) of <Q_support, (x, y, theta), Q_other> with its four terms, as `footlab wpg step --json`");

  m.def("transitions", [](int jobs, bool swing_heights, py::handle robot) {
          if (jobs < 1) throw InputError("--jobs", "must be at least 1");
          const robot::Robot r = load_robot(robot);
          const wpg::TransitionGrid grid;
          return to_python(without_gil([&] {
            return wpg::model_json(r, grid, wpg::evaluate_grid(r, grid, jobs, false, swing_heights));
          }));
        },
        py::arg("jobs") = support::hardware_jobs(), py::kw_only(), py::arg("swing_heights") = false,
        py::arg("robot") = py::none(),
        "The transition model of §5.1.1 on the 15 x 8 x 5 grid: MODEL.json of `footlab wpg transitions` "
        "(swing_heights=True: also every pair of the gait's swing heights, as --swing-heights)");
}

}  // namespace footlab::python
