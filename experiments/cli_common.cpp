#include "experiments/cli_common.hpp"

#include <charconv>
#include <iostream>

#include "support/error.hpp"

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

}  // namespace footlab::experiments
