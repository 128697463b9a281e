// import footlab: the submodules of python/*.cpp and the translation of footlab's errors.
// footlab::InputError -> footlab.InputError, a ValueError whose text is the CLI's one line
// after "footlab: error: " (experiments/main.cpp); footlab::InternalError -> RuntimeError.
#include "python/bindings.hpp"
#include "support/error.hpp"

namespace py = pybind11;

PYBIND11_MODULE(footlab, m) {
  using namespace footlab::python;
  m.doc() = "footlab: the thesis \"Footstep Planning for Humanoid Robots\" made executable (docs/python.md)";
  static py::exception<footlab::InputError> input_error(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const footlab::InputError& e) {
      PyObject* error = PyObject_CallFunction(input_error.ptr(), "s", e.what());
      if (!error) return;
      PyObject_SetAttrString(error, "where", py::str(e.where()).ptr());
      PyErr_SetObject(input_error.ptr(), error);
      Py_DECREF(error);
    } catch (const footlab::InternalError& e) {
      PyErr_SetString(PyExc_RuntimeError, e.what());
    }
  });
  py::module_ automata = m.def_submodule("automata", "2-counter machines (Chapter 2)");
  bind_automata(automata);
  py::module_ reduce = m.def_submodule("reduce", "reductions to 2-counter machines (Chapter 2)");
  bind_reduce(reduce);
  py::module_ wpg = m.def_submodule("wpg", "half-step walking pattern generator, f_sigma, transition model (Ch. 3-5)");
  bind_wpg(wpg);
  py::module_ approx = m.def_submodule("approx", "feasibility and swept-volume approximations (Ch. 3)");
  bind_approx(approx);
  py::module_ planners = m.def_submodule("planners", "footstep planners on ENV.json scenes (Ch. 5-6)");
  bind_planners(planners);
  py::module_ claims = m.def_submodule("claims", "the thesis's claims and footlab reproduce");
  bind_claims(claims);
}
