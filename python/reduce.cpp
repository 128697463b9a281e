// footlab.reduce: SUBSET-SUM -> 2-counter machine (Fig. 2.5, Thm 2.2.1), as `footlab reduce
// subset-sum --json`, the machine as a footlab.automata.Machine.
#include <pybind11/stl.h>

#include "python/automata_types.hpp"
#include "python/bindings.hpp"
#include "python/release.hpp"
#include "reductions/subset_sum_solve.hpp"
#include "support/error.hpp"

namespace footlab::python {

void bind_reduce(py::module_& m) {
  m.def("subset_sum", [](const std::vector<py::int_>& items, const py::int_& target, bool solve, std::uint64_t budget,
                         double time_limit) {
          reductions::SubsetSumInstance instance;
          for (const py::int_& a : items) instance.items.push_back(a.cast<support::BigInt>());
          instance.target = target.cast<support::BigInt>();
          if (time_limit < 0) throw InputError("--time-limit", "must be >= 0 seconds");
          auto machine = std::make_shared<automata::Machine>();
          reductions::SubsetSumReduction r = without_gil([&] { return reductions::reduce_subset_sum(instance); });
          support::Json doc = {{"from", automata::configuration_to_json(r.machine, r.source)},
                               {"to", automata::configuration_to_json(r.machine, r.target)},
                               {"states", r.machine.state_count()},
                               {"transitions", r.machine.transition_count()}};
          if (solve) {
            automata::ReachQuery limits;
            limits.budget = budget;
            limits.time_limit = time_limit;
            doc.update(without_gil([&] { return reductions::solve_subset_sum(instance, r, limits); }));
          }
          py::dict out = to_python(doc);
          out["source"] = from_configuration(r.machine, r.source);
          out["target"] = from_configuration(r.machine, r.target);
          *machine = std::move(r.machine);
          out["machine"] = py::cast(MachineHandle(machine));
          return out;
        },
        py::arg("items"), py::arg("target"), py::kw_only(), py::arg("solve") = false, py::arg("budget") = 0,
        py::arg("time_limit") = 0.0,
        "The machine and query of SUBSET-SUM (items, target); solve=True decides it (engine smt) and decodes the subset");
}

}  // namespace footlab::python
