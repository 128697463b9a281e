// footlab.automata: 2-counter machines (Chapter 2). Machines from a dict or a file of
// docs/formats-automata.md; configurations as (state, x, y) with Python ints of any size;
// reach() with its replayed witness, check(), uturn(), universal().
#include <pybind11/stl.h>

#include "automata/four_vectors.hpp"
#include "automata/reach.hpp"
#include "automata/universal_report.hpp"
#include "automata/uturn.hpp"
#include "automata/witness_check.hpp"
#include "python/automata_types.hpp"
#include "python/bindings.hpp"
#include "python/release.hpp"
#include "support/error.hpp"

namespace footlab::python {

using namespace automata;

MachineHandle load_machine(py::handle source) {
  if (py::isinstance<Machine>(source)) return source.cast<MachineHandle>();
  const Document doc = read_document(source, "machine");
  return std::make_shared<Machine>(machine_from_json(doc.root()));
}

Configuration to_configuration(const Machine& m, py::handle value, const std::string& where) {
  if (!py::isinstance<py::sequence>(value) || py::isinstance<py::str>(value) || py::len(value) != 3)
    throw InputError(where, "expected a configuration (state, x, y)");
  const py::sequence c = value.cast<py::sequence>();
  if (!py::isinstance<py::str>(c[0])) throw InputError(where, "the state must be a state's name");
  const std::string name = c[0].cast<std::string>();
  const auto q = m.find_state(name);
  if (!q) throw InputError(where, "unknown state '" + name + "'");
  for (int i = 1; i <= 2; ++i)
    if (!py::isinstance<py::int_>(c[i]) || py::isinstance<py::bool_>(c[i]))
      throw InputError(where, "x and y must be integers");
  return {*q, c[1].cast<BigInt>(), c[2].cast<BigInt>()};
}

py::tuple from_configuration(const Machine& m, const Configuration& c) {
  return py::make_tuple(m.state_name(c.state), py::cast(c.x), py::cast(c.y));
}

namespace {

// footlab.automata.Witness: a compressed witness (automata/witness.hpp) of its machine.
struct WitnessHandle {
  MachineHandle machine;
  Witness witness;
};

// footlab.automata.ReachResult: the query, its answer and the machine they refer to.
struct ReachAnswer {
  MachineHandle machine;
  ReachQuery query;
  ReachResult result;
};

Witness to_witness(const Machine& m, py::handle value) {
  if (py::isinstance<WitnessHandle>(value)) return value.cast<const WitnessHandle&>().witness;
  if (py::isinstance<ReachAnswer>(value)) {
    const ReachAnswer& a = value.cast<const ReachAnswer&>();
    if (!a.result.witness) throw InputError("witness", "the reach result has no witness (" + answer_text(a.result) + ")");
    return *a.result.witness;
  }
  if (is_path(value)) return read_witness(m, to_path(value));
  const Document doc = read_document(value, "witness");
  const support::JsonField root = doc.root();
  return witness_from_json(m, root.has("witness") ? root["witness"] : root);  // a reach() dict or a bare witness
}

std::optional<Involution> given_involution(const Machine& m, py::handle involution) {
  if (involution.is_none()) return machine_involution(m, "machine");
  const Document doc = read_document(involution, "--involution");
  return involution_from_json(m, doc.root());
}

py::tuple transition_tuple(const Machine& m, const Transition& t) {
  return py::make_tuple(m.state_name(t.from), py::cast(t.dx), py::cast(t.dy), m.state_name(t.to));
}

py::object optional_witness(const ReachAnswer& a) {
  if (!a.result.witness) return py::none();
  return py::cast(WitnessHandle{a.machine, *a.result.witness});
}

}  // namespace

void bind_automata(py::module_& m) {
  py::class_<Machine, MachineHandle>(m, "Machine", "A 2-counter machine (Def. 2.2.1), never changed once made")
      .def(py::init(&load_machine), py::arg("source"), "From a dict of docs/formats-automata.md or a path to such a file")
      .def_property_readonly("states", &Machine::state_names)
      .def_property_readonly("transitions",
                             [](const Machine& self) {
                               py::list list;
                               for (const Transition& t : self.transitions()) list.append(transition_tuple(self, t));
                               return list;
                             }, "(from, dx, dy, to) tuples, the counters' changes as Python ints")
      .def("to_dict", [](const Machine& self) { return to_python(machine_to_json(self)); })
      .def("__repr__", [](const Machine& self) {
        return "<footlab.automata.Machine: " + std::to_string(self.state_count()) + " states, " +
               std::to_string(self.transition_count()) + " transitions>";
      });
  m.def("load", &load_machine, py::arg("source"), "A Machine from a dict or a path (docs/formats-automata.md)");

  py::class_<WitnessHandle>(m, "Witness", "A compressed witness: a walk and counted cycles (automata/witness.hpp)")
      .def_property_readonly("walk", [](const WitnessHandle& w) {
        py::list list;
        for (TransitionId t : w.witness.walk) list.append(transition_tuple(*w.machine, w.machine->transition(t)));
        return list;
      })
      .def_property_readonly("cycles", [](const WitnessHandle& w) {
        return to_python(witness_to_json(*w.machine, w.witness)["cycles"]);
      })
      .def_property_readonly("expanded_length", [](const WitnessHandle& w) { return w.witness.expanded_length(); })
      .def("to_dict", [](const WitnessHandle& w) { return to_python(witness_to_json(*w.machine, w.witness)); });

  py::class_<ReachAnswer>(m, "ReachResult", "The answer of reach(): reachable, unreachable or unknown, with its witness")
      .def_property_readonly("answer", [](const ReachAnswer& a) { return answer_text(a.result); })
      .def_property_readonly("reachable", [](const ReachAnswer& a) -> py::object {
        if (a.result.unknown) return py::none();
        return py::bool_(a.result.reachable);
      })
      .def_property_readonly("unknown_reason", [](const ReachAnswer& a) { return a.result.unknown_reason; })
      .def_property_readonly("witness", &optional_witness)
      .def_property_readonly("source", [](const ReachAnswer& a) { return from_configuration(*a.machine, a.query.source); })
      .def_property_readonly("target", [](const ReachAnswer& a) { return from_configuration(*a.machine, a.query.target); })
      .def_property_readonly("stats", [](const ReachAnswer& a) {
        return to_python(reach_result_to_json(*a.machine, a.query, a.result)["stats"]);
      })
      .def("to_dict", [](const ReachAnswer& a) { return to_python(reach_result_to_json(*a.machine, a.query, a.result)); },
           "The JSON of `footlab 2cm reach --json`")
      .def("check", [](const ReachAnswer& a) {
        if (!a.result.witness) return false;
        return check_witness(*a.machine, a.query.source, a.query.target, *a.result.witness).ok;
      }, "Replays the witness with exact arithmetic (automata/witness_check.hpp); False without one")
      .def("__bool__", [](const ReachAnswer& a) { return a.result.reachable; })
      .def("__repr__", [](const ReachAnswer& a) { return "<footlab.automata.ReachResult: " + answer_text(a.result) + ">"; });

  m.def("reach", [](py::handle machine, py::handle source, py::handle target, const std::string& engine, std::int64_t box,
                    std::uint64_t budget, double time_limit) {
          ReachAnswer a;
          a.machine = load_machine(machine);
          a.query.machine = a.machine.get();
          a.query.source = to_configuration(*a.machine, source, "--from");
          a.query.target = to_configuration(*a.machine, target, "--to");
          if (engine == "fourvec")
            throw InputError("--engine", "fourvec answers with the four vectors of Thm 2.3.2, not a ReachResult: "
                                         "footlab.automata.reach_fourvec");
          a.query.engine = parse_engine(engine, "--engine");
          a.query.box = box;
          if (time_limit < 0) throw InputError("--time-limit", "must be >= 0 seconds");
          if (a.query.engine != Engine::smt && (budget > 0 || time_limit > 0))
            throw InputError(budget > 0 ? "--budget" : "--time-limit", "only the smt engine takes a limit");
          a.query.budget = budget;
          a.query.time_limit = time_limit;
          a.result = without_gil([&] { return automata::reach(a.query); });
          return a;
        },
        py::arg("machine"), py::arg("source"), py::arg("target"), py::kw_only(), py::arg("engine") = "smt",
        py::arg("box") = 1000, py::arg("budget") = 0, py::arg("time_limit") = 0.0,
        "Is target in Access(source)? (Def. 2.2.1), as `footlab 2cm reach`");

  m.def("reach_fourvec", [](py::handle machine, py::handle source, py::handle target) {
          const MachineHandle mh = load_machine(machine);
          const Configuration s = to_configuration(*mh, source, "--from");
          const Configuration t = to_configuration(*mh, target, "--to");
          const std::string where = is_path(machine) ? to_path(machine).string() : std::string("machine");
          const FourVecResult r = without_gil([&] { return reach_fourvec(*mh, s, t, where); });
          return to_python(fourvec_result_to_json(*mh, r));
        },
        py::arg("machine"), py::arg("source"), py::arg("target"),
        "Reachability on a machine with finite guards by the four vectors of Thm 2.3.2 (App. B): the document of "
        "`footlab 2cm reach --engine fourvec --json`");

  m.def("check", [](py::handle machine, py::handle source, py::handle target, py::handle witness) {
          const MachineHandle mh = load_machine(machine);
          const Configuration s = to_configuration(*mh, source, "--from");
          const Configuration t = to_configuration(*mh, target, "--to");
          const Witness w = to_witness(*mh, witness);
          const WitnessCheck c = without_gil([&] { return check_witness(*mh, s, t, w); });
          py::dict d;
          d["valid"] = c.ok;
          d["failure"] = c.failure;
          return d;
        },
        py::arg("machine"), py::arg("source"), py::arg("target"), py::arg("witness"),
        "Replays a witness (a Witness, a ReachResult, a dict or a file), as `footlab 2cm check --json`");

  m.def("uturn", [](py::handle machine, py::handle involution) {
          const MachineHandle mh = load_machine(machine);
          const std::optional<Involution> given = given_involution(*mh, involution);
          const UturnReport r = without_gil([&] { return check_uturn(*mh, given); });
          return to_python(uturn_report_to_json(*mh, r));
        },
        py::arg("machine"), py::kw_only(), py::arg("involution") = py::none(),
        "The U-turn property (Def. 2.2.4), as `footlab 2cm uturn --json`");

  m.def("universal", [](py::handle machine, const std::string& source, py::handle involution, py::handle witness) {
          const MachineHandle mh = load_machine(machine);
          UniversalQuery q;
          q.machine = mh.get();
          const auto q0 = mh->find_state(source);
          if (!q0) throw InputError("--from", "unknown state '" + source + "'");
          q.source = *q0;
          q.involution = given_involution(*mh, involution);
          q.involution_source = involution.is_none() ? "uturn key" : "--involution";
          if (!witness.is_none()) q.target = to_configuration(*mh, witness, "--witness");
          const UniversalReport r = without_gil([&] { return universal_report(q); });
          return to_python(r.doc);
        },
        py::arg("machine"), py::arg("source"), py::kw_only(), py::arg("involution") = py::none(),
        py::arg("witness") = py::none(),
        "Is every configuration reachable from (source, 0, 0)? (Thm 2.2.2, App. A), as `footlab 2cm universal --json`;"
        " witness=(state, x, y) also builds a replayed witness to it");
}

}  // namespace footlab::python
