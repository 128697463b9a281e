#pragma once
// What every binding file shares: JSON <-> Python objects, GMP integers <-> Python ints (exact,
// any size), inputs given as a dict or as a path to a file of docs/formats*.md, and the
// conversion of NumPy arrays.
#include <filesystem>
#include <string>

#include <pybind11/pybind11.h>

#include "support/bigint.hpp"
#include "support/json.hpp"

namespace footlab::python {

namespace py = pybind11;

// JSON null/bool/number/string/array/object -> None/bool/int/float/str/list/dict; a non-finite
// number -> None, as in the CLI's JSON text.
py::object to_python(const support::Json& value);
// The reverse: dict/list/tuple/str/bool/int/float/None, NumPy arrays and scalars (through their
// tolist()); a Python int outside 64 bits becomes a decimal string (the formats' big integers).
// Anything else is an InputError naming `where`.
support::Json to_json(py::handle value, const std::string& where);

// A JSON document given as a dict (named `name` in errors) or as a path (str or os.PathLike) to a
// file (named by its path, as the CLI names it).
struct Document {
  support::Json json;
  std::string where;
  support::JsonField root() const { return {json, where}; }
};
Document read_document(py::handle source, const std::string& name);
bool is_path(py::handle value);
std::filesystem::path to_path(py::handle value);

}  // namespace footlab::python

namespace pybind11::detail {

// mpz_class <-> int, exactly, through the integer's hexadecimal digits.
template <>
struct type_caster<mpz_class> {
  PYBIND11_TYPE_CASTER(mpz_class, const_name("int"));
  bool load(handle source, bool convert);
  static handle cast(const mpz_class& value, return_value_policy, handle);
};

}  // namespace pybind11::detail
