#pragma once
// Helpers shared by the command files cli_<module>.cpp.
#include <cstdint>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "support/json.hpp"

namespace footlab::experiments {

// The default of every --seed flag; recorded in every output that used randomness.
inline constexpr std::uint64_t kDefaultSeed = 20130701;

// Prints a JSON document on stdout (two-space indent, newline).
void print_json(const support::Json& document);

// "a,b,c" -> numbers; InputError naming `flag` on a malformed element.
std::vector<double> parse_number_list(const std::string& text, const std::string& flag);
std::vector<std::string> split(const std::string& text, char separator);

// The points of a file, m coordinates per line separated by blanks (empty lines and lines
// starting with '#' skipped), flattened; InputError naming the file and line.
std::vector<double> read_points(const std::string& path, std::size_t m);

// Adds `--seed` to a command, bound to `seed` (default kDefaultSeed).
CLI::Option* add_seed_flag(CLI::App& command, std::uint64_t& seed);

}  // namespace footlab::experiments
