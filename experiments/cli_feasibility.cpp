// footlab feasibility step|check|build|region|steer: step feasibility regions of Ch. 3 (§3.4-3.5).
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"

namespace footlab::experiments {

void add_feasibility_commands(CLI::App& root) {
  auto* cmd = root.add_subcommand("feasibility", "feasibility of isolated steps and its approximation (Ch. 3, §3.4-3.5)");
  cmd->require_subcommand(1);
}

}  // namespace footlab::experiments
