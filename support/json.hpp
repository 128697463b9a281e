#pragma once
// JSON input with errors that name the file and the JSON path of the offending field.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "support/bigint.hpp"

namespace footlab::support {

using Json = nlohmann::json;

// Parses a JSON file; a missing file or malformed JSON is an InputError naming the file.
Json read_json_file(const std::filesystem::path& path);

// Parses JSON text; `where` names its origin in errors.
Json parse_json(const std::string& text, const std::string& where);

// A JSON value together with its location ("machine.json: transitions[3][1]"), so that every
// accessor can fail with one line naming the file and the field.
class JsonField {
 public:
  JsonField(const Json& value, std::string where) : value_(&value), where_(std::move(where)) {}

  const Json& json() const { return *value_; }
  const std::string& where() const { return where_; }

  JsonField operator[](const std::string& key) const;   // required key of an object
  JsonField operator[](size_t index) const;             // element of an array
  std::optional<JsonField> find(const std::string& key) const;
  bool has(const std::string& key) const;
  size_t size() const;  // of an array (InputError if not an array)
  size_t expect_array(size_t min_size = 0) const;  // the array's size, at least min_size
  void expect_object() const;
  // Rejects keys not in `allowed` (a typo in an input file is an error, not a silent default).
  void expect_keys(std::initializer_list<const char*> allowed) const;

  double as_double() const;
  std::int64_t as_int64() const;
  std::uint64_t as_uint64() const;  // a non-negative integer below 2^64 (seeds, counts)
  std::string as_string() const;
  bool as_bool() const;
  // An integer given as a JSON number or as a decimal string of any length.
  BigInt as_bigint() const;

  [[noreturn]] void fail(const std::string& what) const;

 private:
  const Json* value_;
  std::string where_;
};

// The root field of a document read from `path`.
inline std::string json_root_name(const std::filesystem::path& path) { return path.string(); }

}  // namespace footlab::support
