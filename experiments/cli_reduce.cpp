#include "experiments/cli_reduce.hpp"

namespace footlab::experiments {

CLI::App& reduce_command(CLI::App& root) {
  for (CLI::App* existing : root.get_subcommands([](CLI::App* app) { return app->get_name() == "reduce"; }))
    return *existing;
  CLI::App* reduce = root.add_subcommand("reduce", "Generate instances of the thesis's hardness reductions");
  reduce->require_subcommand(1);
  return *reduce;
}

}  // namespace footlab::experiments
