#pragma once
// Each module's commands live in experiments/cli_<module>.cpp; main.cpp adds them all.
#include <CLI/CLI.hpp>

namespace footlab::experiments {

void add_reproduce_command(CLI::App& root);
void add_sweep_command(CLI::App& root);
void add_bounds_commands(CLI::App& root);

}  // namespace footlab::experiments
