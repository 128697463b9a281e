#pragma once
// Each module's commands live in experiments/cli_<module>.cpp; main.cpp adds them all.
#include <CLI/CLI.hpp>

namespace footlab::experiments {

void add_reproduce_command(CLI::App& root);
void add_sweep_command(CLI::App& root);
void add_bounds_commands(CLI::App& root);
void add_wpg_commands(CLI::App& root);
void add_jumpgrid_commands(CLI::App& root);
void add_approx_commands(CLI::App& root);
void add_geometry_commands(CLI::App& root);
void add_automata_commands(CLI::App& root);
void add_automata_ii_commands(CLI::App& root);  // after add_automata_commands
void add_preview_commands(CLI::App& root);  // after add_wpg_commands
void add_feasibility_commands(CLI::App& root);
void add_plan_continuous_commands(CLI::App& root);  // after the "plan" group (if any)
void add_env_commands(CLI::App& root);
void add_swept_commands(CLI::App& root);
void add_plan_commands(CLI::App& root);  // `plan discrete`; the group is shared (cli_group.hpp)
void add_replan_commands(CLI::App& root);  // `replan` (planners/replanning)
void add_simulate_commands(CLI::App& root);  // `simulate` (planners/simulation)
void add_view_commands(CLI::App& root);  // `view` (planners/view)

}  // namespace footlab::experiments
