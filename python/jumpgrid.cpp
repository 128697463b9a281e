// footlab.jumpgrid: the 2D discrete jump shortest path problem (§2.4, App. D): instances as a
// dict of docs/formats-jumpgrid.md or a path, made from a 3-SAT formula (DIMACS) by the
// reduction of App. D, and solved exactly, as `footlab reduce 3sat-jumpgrid` and
// `footlab jumpgrid solve --json`.
#include <pybind11/stl.h>

#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "python/release.hpp"
#include "reductions/jumpgrid_instance.hpp"
#include "reductions/jumpgrid_report.hpp"
#include "support/error.hpp"

namespace footlab::python {

namespace reductions = footlab::reductions;

namespace {

// A DIMACS formula: its text (a str with a line break) or a path to its file.
reductions::Cnf3 load_formula(py::handle formula) {
  if (py::isinstance<py::str>(formula)) {
    const std::string text = formula.cast<std::string>();
    if (text.find('\n') != std::string::npos) return reductions::parse_dimacs_3cnf(text, "formula");
  }
  if (!is_path(formula)) throw InputError("formula", "expected DIMACS text or a path to a DIMACS file");
  return reductions::read_dimacs_3cnf(to_path(formula));
}

struct Instance {
  reductions::JumpInstance instance;
  std::string where;
};

Instance load_instance(py::handle source) {
  if (is_path(source)) {
    const std::filesystem::path path = to_path(source);
    return {reductions::read_jump_instance(path), path.string()};
  }
  const Document doc = read_document(source, "instance");
  return {reductions::parse_jump_instance(doc.json, doc.where), doc.where};
}

}  // namespace

void bind_jumpgrid(py::module_& m) {
  m.def("from_3sat", [](py::handle formula) {
          const reductions::Cnf3 cnf = load_formula(formula);
          const reductions::JumpInstance instance = without_gil([&] { return reductions::reduce_3sat_to_jumpgrid(cnf); });
          py::dict out = to_python(reductions::jumpgrid_reduction_summary(cnf, instance));
          out["instance"] = to_python(reductions::jump_instance_to_json(instance));
          return out;
        },
        py::arg("formula"),
        "The jump grid of a 3-SAT formula (App. D; DIMACS text or a path, every clause 3 literals over distinct "
        "variables): the summary of `footlab reduce 3sat-jumpgrid --json` with the instance under \"instance\"");

  m.def("solve", [](py::handle instance, const std::string& solver, std::uint64_t max_cells) {
          const Instance given = load_instance(instance);
          reductions::parse_jump_solver(solver);
          return to_python(without_gil([&] {
            return reductions::solve_jump_report(given.instance, solver, given.where, max_cells);
          }));
        },
        py::arg("instance"), py::kw_only(), py::arg("solver") = "bitset",
        py::arg("max_cells") = reductions::kDefaultMaxCells,
        "The exact minimum number of jumps from S to G (§2.4) and one optimal path, checked: the document of "
        "`footlab jumpgrid solve --json` (without \"instance\")");
}

}  // namespace footlab::python
