// footlab 2cm reach|check|from-steps and footlab reduce subset-sum (Chapter 2).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>

#include "automata/hrp2_figure.hpp"
#include "automata/reach.hpp"
#include "automata/stepping.hpp"
#include "automata/stepping_model.hpp"
#include "automata/witness_check.hpp"
#include "experiments/cli_automata_ii.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/cli_reduce.hpp"
#include "experiments/commands.hpp"
#include "reductions/subset_sum.hpp"
#include "reductions/subset_sum_solve.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

namespace {

// --budget and --time-limit of the smt engine (automata/reach.hpp).
struct SmtLimitOptions {
  std::uint64_t budget = 0;
  double time_limit = 0;
  void add_to(CLI::App& command) {
    command.add_option("--budget", budget, "smt: Z3 resource units (rlimit, deterministic); exhausted -> unknown; 0 = none")
        ->capture_default_str();
    command.add_option("--time-limit", time_limit, "smt: wall-clock seconds; reached -> unknown; 0 = none")
        ->capture_default_str();
  }
  void apply(automata::ReachQuery& q) const {
    if (time_limit < 0) throw InputError("--time-limit", "must be >= 0 seconds");
    if (q.engine != automata::Engine::smt && (budget > 0 || time_limit > 0))
      throw InputError(budget > 0 ? "--budget" : "--time-limit", "only the smt engine takes a limit");
    q.budget = budget;
    q.time_limit = time_limit;
  }
};

struct ReachOptions {
  std::string machine, from, to, engine = "smt";
  std::int64_t box = 1000;
  bool json = false;
  SmtLimitOptions limits;
  ExplicitOption explicit_walk;
};

void run_reach(const ReachOptions& o) {
  // --engine fourvec: Thm 2.3.2 / App. B, with the machine's finite guards (experiments/cli_automata_ii.cpp).
  if (o.engine == "fourvec") {
    if (o.limits.budget > 0 || o.limits.time_limit > 0)
      throw InputError(o.limits.budget > 0 ? "--budget" : "--time-limit", "only the smt engine takes a limit");
    return run_reach_fourvec(o.machine, o.from, o.to, o.json);
  }
  const automata::Machine m = automata::read_machine(o.machine);
  automata::ReachQuery q;
  q.machine = &m;
  q.source = automata::parse_configuration(m, o.from, "--from");
  q.target = automata::parse_configuration(m, o.to, "--to");
  q.engine = automata::parse_engine(o.engine, "--engine");
  q.box = o.box;
  o.limits.apply(q);
  const automata::ReachResult r = automata::reach(q);
  support::Json doc = automata::reach_result_to_json(m, q, r);
  if (o.explicit_walk.on && r.witness) doc["explicit_walk"] = o.explicit_walk.walk(m, *r.witness);
  if (o.json) return print_json(doc);
  std::cout << automata::answer_text(r) << " (engine " << o.engine
            << (q.engine == automata::Engine::bfs ? ", box " + std::to_string(o.box) : std::string())
            << (r.unknown ? ", " + r.unknown_reason : std::string()) << ", " << r.stats.seconds << " s)\n";
  if (r.witness)
    std::cout << "witness: walk of " << r.witness->walk.size() << " transitions, " << r.witness->cycles.size()
              << " counted cycles, expanded length " << r.witness->expanded_length().get_str() << " (replayed)\n";
  if (doc.contains("explicit_walk")) std::cout << "explicit walk: " << doc["explicit_walk"].dump() << "\n";
}

struct CheckOptions {
  std::string machine, from, to, witness;
  bool json = false;
};

void run_check(const CheckOptions& o) {
  const automata::Machine m = automata::read_machine(o.machine);
  const auto source = automata::parse_configuration(m, o.from, "--from");
  const auto target = automata::parse_configuration(m, o.to, "--to");
  const automata::Witness w = automata::read_witness(m, o.witness);
  const automata::WitnessCheck check = automata::check_witness(m, source, target, w);
  if (o.json) return print_json({{"valid", check.ok}, {"failure", check.failure}});
  std::cout << (check.ok ? "valid witness" : "invalid witness: " + check.failure) << "\n";
}

struct FromStepsOptions {
  std::string steps, output;
  double resolution = 0;
  std::optional<double> angle_resolution;  // absent: exact angles
  bool json = false;
};

void run_from_steps(const FromStepsOptions& o) {
  const std::optional<double> angle_step = o.angle_resolution;
  const automata::SteppingCapabilities caps = automata::read_capabilities(o.steps, angle_step);
  const automata::SteppingMachine sm =
      automata::stepping_to_machine(caps, o.resolution, 100'000, caps.source == "wpg-model" ? "--angle-resolution" : "theta");
  if (!o.output.empty()) automata::write_machine(o.output, sm.machine);
  double max_angle_rounding = 0;
  for (const automata::TwoStepSequence& s : caps.sequences) max_angle_rounding = std::max(max_angle_rounding, s.theta_rounding_deg);
  // §2.1's rounding: each transition's displacement, rotated into the absolute frame, snapped
  // to the grid: a converted step is within rho / sqrt 2 of the input's (and, the rotation being
  // an isometry, so is its displacement in the support foot's frame).
  support::Json report = {{"source", caps.source},
                          {"sequences", caps.sequences.size()},
                          {"states", sm.machine.state_count()},
                          {"transitions", sm.machine.transition_count()},
                          {"merged", sm.merged},
                          {"resolution", sm.resolution},
                          {"max_snapping_error", sm.max_snapping_error},
                          {"snapping_error_bound", sm.resolution * std::sqrt(0.5)},
                          {"angle_resolution_deg", angle_step.value_or(1e-9)},
                          {"max_angle_rounding_deg", max_angle_rounding},
                          {"half_turn", sm.machine.uturn.has_value()},
                          {"output", o.output.empty() ? support::Json(nullptr) : support::Json(o.output)}};
  if (o.output.empty()) report["machine"] = automata::machine_to_json(sm.machine);
  if (o.json || o.output.empty()) return print_json(report);
  std::cout << sm.machine.state_count() << " states, " << sm.machine.transition_count() << " transitions ("
            << caps.sequences.size() << " " << (caps.source == "wpg-model" ? "model rows" : "sequences") << ", "
            << sm.merged << " merged), largest snapping error " << sm.max_snapping_error << " (bound rho/sqrt 2 = "
            << sm.resolution * std::sqrt(0.5) << ")";
  if (caps.source == "wpg-model") std::cout << ", largest angle rounding " << max_angle_rounding << " deg";
  std::cout << " -> " << o.output << "\n";
}

struct ReachableOptions {
  FromStepsOptions convert;
  int steps = 3;
};

// The reachable set from the initial configuration within --steps transitions, drawn.
void run_reachable(const ReachableOptions& o) {
  if (o.steps < 1 || o.steps > 6) throw InputError("--steps", "expected 1 to 6");
  if (o.convert.output.empty()) throw InputError("--output", "expected a .png or .svg file");
  const automata::SteppingCapabilities caps = automata::read_capabilities(o.convert.steps, o.convert.angle_resolution);
  const automata::SteppingMachine sm = automata::stepping_to_machine(
      caps, o.convert.resolution, 100'000, caps.source == "wpg-model" ? "--angle-resolution" : "theta");
  const automata::ReachableFigure fig = automata::draw_reachable_set(caps, sm, o.steps, o.convert.output);
  support::Json counts = support::Json::array();
  for (std::size_t k = 0; k < fig.cells.size(); ++k)
    counts.push_back({{"steps", k}, {"configurations", fig.configurations[k]}, {"cells", fig.cells[k]}});
  if (o.convert.json) return print_json({{"first_reached", counts}, {"output", o.convert.output}});
  for (std::size_t k = 0; k < fig.cells.size(); ++k)
    std::cout << k << " steps: " << fig.configurations[k] << " configurations, " << fig.cells[k]
              << " grid points first reached\n";
  std::cout << "-> " << o.convert.output << "\n";
}

struct SubsetSumOptions {
  std::string items, target, output;
  bool json = false, solve = false;
  SmtLimitOptions limits;
};

std::vector<support::BigInt> parse_bigint_list(const std::string& text, const std::string& flag) {
  std::vector<support::BigInt> values;
  for (const std::string& part : split(text, ',')) {
    auto v = support::parse_bigint(part);
    if (!v) throw InputError(flag, "'" + part + "' is not an integer (expected a comma-separated list)");
    values.push_back(*v);
  }
  return values;
}

void run_subset_sum(const SubsetSumOptions& o) {
  reductions::SubsetSumInstance instance;
  instance.items = parse_bigint_list(o.items, "--items");
  auto b = support::parse_bigint(o.target);
  if (!b) throw InputError("--target", "'" + o.target + "' is not an integer");
  instance.target = *b;
  const reductions::SubsetSumReduction r = reductions::reduce_subset_sum(instance);
  if (!o.output.empty()) automata::write_machine(o.output, r.machine);
  support::Json doc = {{"from", automata::configuration_to_json(r.machine, r.source)},
                       {"to", automata::configuration_to_json(r.machine, r.target)},
                       {"states", r.machine.state_count()},
                       {"transitions", r.machine.transition_count()},
                       {"output", o.output.empty() ? support::Json(nullptr) : support::Json(o.output)}};
  if (o.output.empty() && o.json) doc["machine"] = automata::machine_to_json(r.machine);
  if (o.solve) {
    automata::ReachQuery limits;
    limits.engine = automata::Engine::smt;
    o.limits.apply(limits);
    doc.update(reductions::solve_subset_sum(instance, r, limits));
  }
  if (o.json) return print_json(doc);
  std::cout << "query: (" << automata::format_configuration(r.machine, r.source) << ") -> ("
            << automata::format_configuration(r.machine, r.target) << ")";
  if (!o.output.empty()) std::cout << ", machine in " << o.output;
  std::cout << "\n";
  if (o.solve)
    std::cout << (doc["answer"] == "reachable" ? "reachable, subset " + doc["subset"].dump()
                  : doc["answer"] == "unknown"  ? "unknown: " + doc["unknown_reason"].get<std::string>()
                                                : std::string("unreachable"))
              << "\n";
  if (o.output.empty() && !o.json) print_json(automata::machine_to_json(r.machine));
}

}  // namespace

void add_automata_commands(CLI::App& root) {
  CLI::App* cm = root.add_subcommand("2cm", "2-counter machines (Chapter 2): reachability, stepping capabilities");
  cm->require_subcommand(1);

  auto reach_opts = std::make_shared<ReachOptions>();
  CLI::App* reach = cm->add_subcommand("reach", "Is (q',x',y') reachable from (q,x,y)? (Def. 2.2.1)");
  reach->add_option("machine", reach_opts->machine, "Machine JSON")->required();
  reach->add_option("--from", reach_opts->from, "Source configuration q,x,y")->required();
  reach->add_option("--to", reach_opts->to, "Target configuration q,x,y")->required();
  reach->add_option("--engine", reach_opts->engine, "smt (exact), bfs (box baseline) or fourvec (finite guards, App. B)")->capture_default_str();
  reach->add_option("--box", reach_opts->box, "bfs: half-width R of the box around the source")->capture_default_str();
  reach->add_flag("--json", reach_opts->json, "Print the answer as JSON");
  reach_opts->limits.add_to(*reach);
  reach_opts->explicit_walk.add_to(*reach);
  reach->callback([reach_opts] { run_reach(*reach_opts); });

  auto check_opts = std::make_shared<CheckOptions>();
  CLI::App* check = cm->add_subcommand("check", "Replay a compressed witness with exact arithmetic");
  check->add_option("machine", check_opts->machine, "Machine JSON")->required();
  check->add_option("--from", check_opts->from, "Source configuration q,x,y")->required();
  check->add_option("--to", check_opts->to, "Target configuration q,x,y")->required();
  check->add_option("--witness", check_opts->witness, "Witness JSON (or the output of 2cm reach --json)")->required();
  check->add_flag("--json", check_opts->json, "Print the verdict as JSON");
  check->callback([check_opts] { run_check(*check_opts); });

  auto steps_opts = std::make_shared<FromStepsOptions>();
  CLI::App* steps = cm->add_subcommand("from-steps", "Stepping capabilities or MODEL.json -> 2-counter machine (§2.1)");
  steps->add_option("steps", steps_opts->steps, "Stepping capabilities JSON, or MODEL.json of wpg transitions")->required();
  steps->add_option("--resolution", steps_opts->resolution, "Grid resolution rho (length unit of the input)")->required();
  steps->add_option("--angle-resolution", steps_opts->angle_resolution,
                    "MODEL.json: round the angles to multiples of this many degrees (360 / n); default 1e-9");
  steps->add_option("-o,--output", steps_opts->output, "Machine JSON to write");
  steps->add_flag("--json", steps_opts->json, "Print the report as JSON");
  steps->callback([steps_opts] { run_from_steps(*steps_opts); });

  auto reachable_opts = std::make_shared<ReachableOptions>();
  CLI::App* reachable = cm->add_subcommand("reachable", "Draw the reachable set of converted stepping capabilities within a few steps (§2.1)");
  reachable->add_option("steps", reachable_opts->convert.steps, "Stepping capabilities JSON, or MODEL.json of wpg transitions")->required();
  reachable->add_option("--resolution", reachable_opts->convert.resolution, "Grid resolution rho")->required();
  reachable->add_option("--angle-resolution", reachable_opts->convert.angle_resolution, "MODEL.json: as for from-steps");
  reachable->add_option("--steps", reachable_opts->steps, "Number of steps (1 to 6)")->capture_default_str();
  reachable->add_option("-o,--output", reachable_opts->convert.output, "Figure to write (.png or .svg)")->required();
  reachable->add_flag("--json", reachable_opts->convert.json, "Print the counts as JSON");
  reachable->callback([reachable_opts] { run_reachable(*reachable_opts); });

  auto ss_opts = std::make_shared<SubsetSumOptions>();
  CLI::App* ss = reduce_command(root).add_subcommand("subset-sum", "SUBSET-SUM -> 2-counter machine (Fig. 2.5, Thm 2.2.1)");
  ss->add_option("--items", ss_opts->items, "a1,...,ap (integers of any length)")->required();
  ss->add_option("--target", ss_opts->target, "b")->required();
  ss->add_option("-o,--output", ss_opts->output, "Machine JSON to write");
  ss->add_flag("--solve", ss_opts->solve, "Also decide the query (engine smt) and decode the subset");
  ss->add_flag("--json", ss_opts->json, "Print the query as JSON");
  ss_opts->limits.add_to(*ss);
  ss->callback([ss_opts] { run_subset_sum(*ss_opts); });
}

}  // namespace footlab::experiments
