#include "python/convert.hpp"

#include <cmath>

#include "support/error.hpp"

namespace pybind11::detail {

bool type_caster<mpz_class>::load(handle source, bool convert) {
  if (!source || PyFloat_Check(source.ptr())) return false;
  if (!convert && !PyLong_Check(source.ptr())) return false;
  object index = reinterpret_steal<object>(PyNumber_Index(source.ptr()));
  if (!index) {
    PyErr_Clear();
    return false;
  }
  object hex = reinterpret_steal<object>(PyNumber_ToBase(index.ptr(), 16));  // "-0x1f"
  if (!hex) throw error_already_set();
  return value.set_str(hex.cast<std::string>(), 0) == 0;
}

handle type_caster<mpz_class>::cast(const mpz_class& value, return_value_policy, handle) {
  const std::string hex = value.get_str(16);
  return PyLong_FromString(hex.c_str(), nullptr, 16);
}

}  // namespace pybind11::detail

namespace footlab::python {

py::object to_python(const support::Json& value) {
  using T = support::Json::value_t;
  switch (value.type()) {
    case T::null:
    case T::discarded: return py::none();
    case T::boolean: return py::bool_(value.get<bool>());
    case T::number_integer: return py::int_(value.get<std::int64_t>());
    case T::number_unsigned: return py::int_(value.get<std::uint64_t>());
    case T::number_float: {
      // As the CLI's JSON text has it: a non-finite number is written as null.
      const double v = value.get<double>();
      return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
    }
    case T::string: return py::str(value.get_ref<const std::string&>());
    case T::binary: return py::bytes(std::string(value.get_binary().begin(), value.get_binary().end()));
    case T::array: {
      py::list list(value.size());
      for (std::size_t i = 0; i < value.size(); ++i) list[i] = to_python(value[i]);
      return list;
    }
    case T::object: {
      py::dict dict;
      for (const auto& [key, item] : value.items()) dict[py::str(key)] = to_python(item);
      return dict;
    }
  }
  return py::none();
}

support::Json to_json(py::handle value, const std::string& where) {
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    const mpz_class v = value.cast<mpz_class>();
    // As nlohmann's parser reads JSON text: non-negative integers unsigned, negative ones signed.
    if (v.fits_ulong_p()) return static_cast<std::uint64_t>(v.get_ui());
    if (v.fits_slong_p()) return static_cast<std::int64_t>(v.get_si());
    return v.get_str();
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance<py::dict>(value)) {
    support::Json object = support::Json::object();
    for (auto [key, item] : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(key)) throw InputError(where, "a key is not a string: " + py::repr(key).cast<std::string>());
      const std::string k = key.cast<std::string>();
      object[k] = to_json(item, where + "." + k);
    }
    return object;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    support::Json array = support::Json::array();
    std::size_t i = 0;
    for (py::handle item : value) array.push_back(to_json(item, where + "[" + std::to_string(i++) + "]"));
    return array;
  }
  if (py::hasattr(value, "tolist")) return to_json(value.attr("tolist")(), where);  // NumPy arrays and scalars
  throw InputError(where, "cannot be written as JSON: " + py::repr(value.get_type()).cast<std::string>());
}

bool is_path(py::handle value) {
  return py::isinstance<py::str>(value) || py::hasattr(value, "__fspath__");
}

std::filesystem::path to_path(py::handle value) {
  return py::module_::import("os").attr("fsdecode")(value).cast<std::string>();
}

Document read_document(py::handle source, const std::string& name) {
  if (is_path(source)) {
    const std::filesystem::path path = to_path(source);
    return {support::read_json_file(path), support::json_root_name(path)};
  }
  if (py::isinstance<py::dict>(source)) return {to_json(source, name), name};
  throw InputError(name, "expected a dict or a path to a JSON file, got " + py::repr(source.get_type()).cast<std::string>());
}

}  // namespace footlab::python
