#pragma once
// The Python side of automata/ shared by python/automata.cpp and python/reduce.cpp.
#include <memory>

#include "automata/machine.hpp"
#include "automata/witness.hpp"
#include "python/convert.hpp"

namespace footlab::python {

// footlab.automata.Machine: never changed once made, shared by the results that refer to it.
using MachineHandle = std::shared_ptr<automata::Machine>;

// A Machine, a dict of docs/formats-automata.md or a path to such a file.
MachineHandle load_machine(py::handle source);
// (state name, x, y) with Python ints of any size; InputError naming `where` otherwise.
automata::Configuration to_configuration(const automata::Machine& m, py::handle value, const std::string& where);
py::tuple from_configuration(const automata::Machine& m, const automata::Configuration& c);

}  // namespace footlab::python
