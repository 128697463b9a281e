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
  struct Submodule {
    const char* name;
    const char* doc;
    void (*bind)(py::module_&);
  };
  const Submodule submodules[] = {
      {"automata", "2-counter machines (Chapter 2)", bind_automata},
      {"reduce", "reductions to 2-counter machines (Chapter 2)", bind_reduce},
      {"jumpgrid", "the 2D discrete jump shortest path problem and its 3-SAT reduction (§2.4, App. D)", bind_jumpgrid},
      {"bounds", "the sensitivity bounds of §4.3 (Theorems 4.3.1 and 4.3.2)", bind_bounds},
      {"wpg", "half-step walking pattern generator, f_sigma, transition model (Ch. 3-5)", bind_wpg},
      {"approx", "feasibility and swept-volume approximations (Ch. 3, §5.1.2)", bind_approx},
      {"planners", "footstep planners on ENV.json scenes (Ch. 5-6)", bind_planners},
      {"claims", "the thesis's claims and footlab reproduce", bind_claims},
  };
  for (const Submodule& sub : submodules) {
    py::module_ module = m.def_submodule(sub.name, sub.doc);
    sub.bind(module);
  }
}
