// footlab <module> <verb> [options]. Bad input: one line "footlab: error: ..." and exit 2;
// a broken internal invariant: exit 3.
#include <iostream>

#include <CLI/CLI.hpp>

#include "experiments/commands.hpp"
#include "support/error.hpp"
#include "support/heap.hpp"

int main(int argc, char** argv) {
  using namespace footlab;
  support::keep_freed_memory();
  CLI::App app{"footlab: the thesis \"Footstep Planning for Humanoid Robots\" made executable"};
  app.require_subcommand(1);
  app.fallthrough(false);
  experiments::add_reproduce_command(app);
  experiments::add_sweep_command(app);
  experiments::add_bounds_commands(app);
  experiments::add_wpg_commands(app);
  experiments::add_jumpgrid_commands(app);
  experiments::add_approx_commands(app);
  experiments::add_geometry_commands(app);
  experiments::add_automata_commands(app);
  experiments::add_automata_ii_commands(app);
  experiments::add_preview_commands(app);
  experiments::add_feasibility_commands(app);
  experiments::add_env_commands(app);
  experiments::add_swept_commands(app);
  experiments::add_plan_commands(app);
  experiments::add_plan_continuous_commands(app);  // after add_plan_commands: fetches the "plan" group
  experiments::add_replan_commands(app);
  experiments::add_simulate_commands(app);
  experiments::add_view_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a verdict (e.g. reproduce with a failed claim), already reported
  } catch (const CLI::ParseError& e) {
    std::cerr << "footlab: error: " << e.what() << "\n";
    return 2;
  } catch (const InputError& e) {
    std::cerr << "footlab: error: " << e.what() << "\n";
    return 2;
  } catch (const InternalError& e) {
    std::cerr << "footlab: internal error: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "footlab: internal error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
