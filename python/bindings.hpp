#pragma once
// One binding function per module of footlab (python/<module>.cpp), each filling its submodule.
#include <pybind11/pybind11.h>

namespace footlab::python {

void bind_automata(pybind11::module_& m);
void bind_reduce(pybind11::module_& m);
void bind_jumpgrid(pybind11::module_& m);
void bind_bounds(pybind11::module_& m);
void bind_wpg(pybind11::module_& m);
void bind_approx(pybind11::module_& m);
void bind_planners(pybind11::module_& m);
void bind_claims(pybind11::module_& m);

}  // namespace footlab::python
