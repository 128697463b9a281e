#pragma once
// A command group (`footlab plan ...`) shared by several command files: the first
// add_*_commands creates it, the next ones fetch it and add their verbs.
#include <string>

#include <CLI/CLI.hpp>

namespace footlab::experiments {

inline CLI::App& command_group(CLI::App& root, const std::string& name, const std::string& description) {
  const auto existing = root.get_subcommands([&](CLI::App* sub) { return sub->get_name() == name; });
  if (!existing.empty()) return *existing.front();
  CLI::App* group = root.add_subcommand(name, description);
  group->require_subcommand(1);
  return *group;
}

}  // namespace footlab::experiments
