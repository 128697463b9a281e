#include "support/json.hpp"

#include <cmath>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::support {

Json parse_json(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error, and out_of_range (406) for a number beyond a double (1e999): both bad input.
    throw InputError(where, std::string("malformed JSON: ") + e.what());
  }
}

Json read_json_file(const std::filesystem::path& path) { return parse_json(read_file(path), path.string()); }

namespace {
std::string child(const std::string& where, const std::string& key) {
  const bool root = where.find(": ") == std::string::npos;
  return root ? where + ": " + key : where + "." + key;
}
std::string element(const std::string& where, size_t index) {
  const bool root = where.find(": ") == std::string::npos;
  return (root ? where + ": " : where) + "[" + std::to_string(index) + "]";
}
}  // namespace

void JsonField::fail(const std::string& what) const { throw InputError(where_, what); }

void JsonField::expect_object() const {
  if (!value_->is_object()) fail("expected an object, found " + std::string(value_->type_name()));
}

JsonField JsonField::operator[](const std::string& key) const {
  expect_object();
  auto it = value_->find(key);
  if (it == value_->end()) throw InputError(child(where_, key), "missing required field");
  return JsonField(*it, child(where_, key));
}

std::optional<JsonField> JsonField::find(const std::string& key) const {
  expect_object();
  auto it = value_->find(key);
  if (it == value_->end()) return std::nullopt;
  return JsonField(*it, child(where_, key));
}

bool JsonField::has(const std::string& key) const { return value_->is_object() && value_->contains(key); }

size_t JsonField::size() const {
  if (!value_->is_array()) fail("expected an array, found " + std::string(value_->type_name()));
  return value_->size();
}

size_t JsonField::expect_array(size_t min_size) const {
  const size_t n = size();
  if (n < min_size) fail("expected at least " + std::to_string(min_size) + " elements, found " + std::to_string(n));
  return n;
}

void JsonField::expect_keys(std::initializer_list<const char*> allowed) const {
  expect_object();
  for (auto it = value_->begin(); it != value_->end(); ++it) {
    bool known = false;
    for (const char* a : allowed) known = known || it.key() == a;
    if (!known) throw InputError(child(where_, it.key()), "unknown field");
  }
}

JsonField JsonField::operator[](size_t index) const {
  const size_t n = size();
  if (index >= n) fail("expected at least " + std::to_string(index + 1) + " elements, found " + std::to_string(n));
  return JsonField((*value_)[index], element(where_, index));
}

double JsonField::as_double() const {
  if (!value_->is_number()) fail("expected a number, found " + std::string(value_->type_name()));
  const double v = value_->get<double>();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}

std::uint64_t JsonField::as_uint64() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer()) fail("must not be negative");
  if (value_->is_string()) {
    const BigInt v = as_bigint();
    if (v < 0) fail("must not be negative");
    if (v > BigInt("18446744073709551615")) fail("integer does not fit in 64 bits");
    return std::stoull(v.get_str());
  }
  fail("expected an integer, found " + std::string(value_->is_number() ? "a non-integer number" : value_->type_name()));
}

std::int64_t JsonField::as_int64() const {
  if (value_->is_number_integer()) {
    if (value_->is_number_unsigned() && value_->get<std::uint64_t>() > static_cast<std::uint64_t>(INT64_MAX))
      fail("integer does not fit in 64 bits");
    return value_->get<std::int64_t>();
  }
  if (value_->is_string()) {
    const BigInt v = as_bigint();
    if (!fits_int64(v)) fail("integer does not fit in 64 bits");
    return to_int64(v);
  }
  fail("expected an integer, found " + std::string(value_->is_number() ? "a non-integer number" : value_->type_name()));
}

std::string JsonField::as_string() const {
  if (!value_->is_string()) fail("expected a string, found " + std::string(value_->type_name()));
  return value_->get<std::string>();
}

bool JsonField::as_bool() const {
  if (!value_->is_boolean()) fail("expected true or false, found " + std::string(value_->type_name()));
  return value_->get<bool>();
}

BigInt JsonField::as_bigint() const {
  if (value_->is_number_integer()) {
    if (value_->is_number_unsigned()) return BigInt(std::to_string(value_->get<std::uint64_t>()));
    return BigInt(std::to_string(value_->get<std::int64_t>()));
  }
  if (value_->is_string()) {
    auto parsed = parse_bigint(value_->get<std::string>());
    if (!parsed) fail("expected a decimal integer, found \"" + value_->get<std::string>() + "\"");
    return *parsed;
  }
  fail("expected an integer (a JSON integer or a decimal string), found " +
       std::string(value_->is_number() ? "a non-integer number" : value_->type_name()));
}

}  // namespace footlab::support
