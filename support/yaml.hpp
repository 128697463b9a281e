#pragma once
// YAML input (experiment configs), converted to JSON so that the same JsonField accessors
// and error messages serve both formats.
#include <filesystem>

#include "support/json.hpp"

namespace footlab::support {

// Reads a YAML file as JSON: scalars that parse as integers or numbers become numbers,
// true/false become booleans, everything else strings. InputError naming the file and line
// when the YAML is malformed.
Json read_yaml_file(const std::filesystem::path& path);

}  // namespace footlab::support
