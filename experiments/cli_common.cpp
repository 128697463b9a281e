#include "experiments/cli_common.hpp"

#include <charconv>
#include <cmath>
#include <algorithm>
#include <iostream>
#include <sstream>

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::experiments {

void print_json(const support::Json& document) { std::cout << document.dump(2) << "\n"; }

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  size_t start = 0;
  for (;;) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return parts;
    start = end + 1;
  }
}

std::vector<double> parse_number_list(const std::string& text, const std::string& flag) {
  std::vector<double> values;
  for (const std::string& part : split(text, ',')) {
    double v = 0;
    auto [p, ec] = std::from_chars(part.data(), part.data() + part.size(), v);
    if (part.empty() || ec != std::errc() || p != part.data() + part.size())
      throw InputError(flag, "'" + part + "' is not a number (expected a comma-separated list of numbers)");
    values.push_back(v);
  }
  return values;
}

CLI::Option* add_seed_flag(CLI::App& command, std::uint64_t& seed) {
  seed = kDefaultSeed;
  return command.add_option("--seed", seed, "Seed of every random choice (recorded in the output)")
      ->capture_default_str();
}

// One point per line, coordinates separated by blanks; empty lines and lines starting with
// '#' are skipped.
std::vector<double> read_points(const std::string& path, std::size_t m) {
  const std::string text = support::read_file(path);
  std::istringstream in(text);
  std::string line;
  std::vector<double> out;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    std::size_t pos = line.find_first_not_of(" \t\r");
    if (pos == std::string::npos || line[pos] == '#') continue;
    std::size_t count = 0;
    while (pos < line.size()) {
      const std::size_t end = std::min(line.find_first_of(" \t\r", pos), line.size());
      double v = 0;
      auto [ptr, ec] = std::from_chars(line.data() + pos, line.data() + end, v);
      if (ec != std::errc() || ptr != line.data() + end || !std::isfinite(v))
        throw InputError(path + ": line " + std::to_string(number),
                         "'" + line.substr(pos, end - pos) + "' is not a finite number");
      out.push_back(v);
      ++count;
      pos = line.find_first_not_of(" \t\r", end);
      if (pos == std::string::npos) break;
    }
    if (count != m)
      throw InputError(path + ": line " + std::to_string(number),
                       "expected " + std::to_string(m) + " coordinates, found " + std::to_string(count));
  }
  return out;
}

}  // namespace footlab::experiments
