#pragma once
// The `footlab reduce <problem>` group, shared by every reduction's command file: each file
// calls reduce_command(root) and adds its own verb to the group.
#include <CLI/CLI.hpp>

namespace footlab::experiments {

// The `reduce` subcommand of `root`, created on first use.
CLI::App& reduce_command(CLI::App& root);

}  // namespace footlab::experiments
