// footlab 2cm uturn|universal|from-minsky|run (§2.2.2, §2.3, Appendices A-C), and the fourvec
// engine of `2cm reach`.
#include <iostream>

#include "automata/four_vectors.hpp"
#include "automata/guarded.hpp"
#include "automata/minsky.hpp"
#include "automata/universal.hpp"
#include "automata/universal_report.hpp"
#include "automata/uturn.hpp"
#include "experiments/cli_automata_ii.hpp"
#include "experiments/cli_common.hpp"
#include "experiments/commands.hpp"
#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::experiments {

namespace {
using namespace automata;

struct UturnOptions {
  std::string machine, involution;
  bool json = false;
  ExplicitOption explicit_walk;
};

std::optional<Involution> given_involution(const Machine& m, const std::string& machine_file,
                                           const std::string& involution_file) {
  if (!involution_file.empty()) return read_involution(m, involution_file);
  return machine_involution(m, machine_file);
}

void run_uturn(const UturnOptions& o) {
  const Machine m = read_machine(o.machine);
  const UturnReport r = check_uturn(m, given_involution(m, o.machine, o.involution));
  support::Json doc = uturn_report_to_json(m, r);
  if (o.explicit_walk.on) {
    support::Json walks = support::Json::object();
    for (StateId q = 0; q < r.witnesses.size(); ++q)
      if (r.witnesses[q]) walks[m.state_name(q)] = o.explicit_walk.walk(m, *r.witnesses[q]);
    doc["uturn_explicit_paths"] = std::move(walks);
  }
  if (o.json) return print_json(doc);
  std::cout << (r.uturn ? "U-turn property holds" : "no U-turn property") << ": " << r.reason << "\n";
  if (r.searched)
    std::cout << "involution search: " << r.search.nodes << " assignments, " << r.search.signature_classes
              << " signature classes, " << r.search.seconds << " s\n";
  if (r.involution) std::cout << "involution: " << involution_to_json(m, *r.involution).dump() << "\n";
  for (StateId q = 0; q < r.witnesses.size(); ++q) {
    if (!r.witnesses[q]) continue;
    const Witness& w = *r.witnesses[q];
    std::cout << "U-turn path of " << m.state_name(q) << ": walk of " << w.walk.size() << " transitions, "
              << w.cycles.size() << " counted cycles, expanded length " << w.expanded_length().get_str() << "\n";
    if (o.explicit_walk.on) std::cout << "  explicit: " << doc["uturn_explicit_paths"][m.state_name(q)].dump() << "\n";
  }
}

struct UniversalOptions {
  std::string machine, from, involution, witness, output;
  bool json = false;
  ExplicitOption explicit_walk;
};

Configuration parse_target(const Machine& m, StateId q0, const std::string& text) {
  const auto parts = split(text, ',');
  if (parts.size() == 2) return parse_configuration(m, m.state_name(q0) + "," + text, "--witness");
  return parse_configuration(m, text, "--witness");
}

void run_universal(const UniversalOptions& o) {
  const Machine m = read_machine(o.machine);
  const auto q0 = m.find_state(o.from);
  if (!q0) throw InputError("--from", "unknown state '" + o.from + "'");
  UniversalQuery query;
  query.machine = &m;
  query.source = *q0;
  query.involution = given_involution(m, o.machine, o.involution);
  query.involution_source = !o.involution.empty() ? "--involution" : "uturn key";
  if (!o.witness.empty()) query.target = parse_target(m, *q0, o.witness);
  UniversalReport report = universal_report(query);
  support::Json& doc = report.doc;
  if (!doc["uturn"].get<bool>()) {
    if (o.json) return print_json(doc);
    std::cout << doc["reason"].get<std::string>() << "\n";
    return;
  }
  if (report.witness) {
    if (o.explicit_walk.on) doc["explicit_walk"] = o.explicit_walk.walk(m, *report.witness);
    if (!o.output.empty()) support::write_file_atomic(o.output, witness_to_json(m, *report.witness).dump(1) + "\n");
  }
  if (o.json) return print_json(doc);
  std::cout << (doc["universal"].get<bool>() ? "universal" : "not universal") << " from " << o.from << ": "
            << doc["reason"].get<std::string>() << " (" << doc["seconds"].get<double>() << " s)\n";
  if (doc.contains("witness"))
    std::cout << "witness to " << format_configuration(m, parse_target(m, *q0, o.witness)) << ": walk of "
              << doc["witness"]["walk"].size() << " transitions, " << doc["witness"]["cycles"].size()
              << " counted cycles, expanded length " << doc["witness_expanded_length"].get<std::string>()
              << " (replayed)" << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
  if (doc.contains("explicit_walk")) std::cout << "explicit walk: " << doc["explicit_walk"].dump() << "\n";
}

struct FromMinskyOptions {
  std::string program, output;
  bool json = false;
};

void run_from_minsky(const FromMinskyOptions& o) {
  const MinskyProgram p = read_minsky(o.program);
  const GuardedMachine g = minsky_to_guarded(p);
  write_machine(o.output, g.machine);
  support::Json doc = {{"instructions", p.instructions.size()},
                       {"states", g.machine.state_count()},
                       {"transitions", g.machine.transition_count()},
                       {"start", g.machine.state_name(g.state_of_label[p.start])},
                       {"output", o.output}};
  if (o.json) return print_json(doc);
  std::cout << p.instructions.size() << " instructions -> " << g.machine.state_count() << " states, "
            << g.machine.transition_count() << " transitions with zero-test guards (Thm 2.3.1) -> " << o.output << "\n";
}

struct RunOptions {
  std::string machine, from;
  std::uint64_t steps = 100;
  bool json = false;
};

void run_run(const RunOptions& o) {
  const support::Json doc = support::read_json_file(o.machine);
  if (looks_like_minsky(doc)) {
    const MinskyProgram p = minsky_from_json(support::JsonField(doc, o.machine));
    const auto parts = split(o.from, ',');
    if (parts.size() != 3) throw InputError("--from", "expected 'label,x,y'");
    MinskyConfiguration c;
    bool found = false;
    for (std::size_t i = 0; i < p.instructions.size(); ++i)
      if (p.instructions[i].label == parts[0]) c.label = i, found = true;
    if (!found) throw InputError("--from", "unknown label '" + parts[0] + "'");
    auto x = support::parse_bigint(parts[1]), y = support::parse_bigint(parts[2]);
    if (!x || !y) throw InputError("--from", "counters must be integers");
    c.x = *x, c.y = *y;
    const MinskyRun run = run_minsky(p, c, o.steps);
    support::Json trace = support::Json::array();
    for (const auto& t : run.trace) trace.push_back({p.instructions[t.label].label, t.x.get_str(), t.y.get_str()});
    const support::Json out = {{"kind", "minsky"}, {"steps", run.trace.size() - 1}, {"stop", to_string(run.stop)}, {"trace", trace}};
    if (o.json) return print_json(out);
    std::cout << "Minsky program: " << run.trace.size() - 1 << " steps, stop: " << to_string(run.stop) << ", last "
              << trace.back().dump() << "\n";
    return;
  }
  const Machine m = machine_from_json(support::JsonField(doc, o.machine));
  const Guards guards = machine_guards(m, o.machine);
  const GuardedRun run = run_guarded(m, guards, parse_configuration(m, o.from, "--from"), o.steps);
  support::Json out = guarded_run_to_json(m, run);
  out["kind"] = "guarded";
  if (o.json) return print_json(out);
  std::cout << "guarded machine: " << run.taken.size() << " steps, stop: " << to_string(run.stop) << ", last "
            << format_configuration(m, run.trace.back()) << "\n";
}
}  // namespace

void ExplicitOption::add_to(CLI::App& command) {
  command.add_flag("--explicit", on, "Also print the expanded walk of every witness (they are compressed otherwise)");
  command.add_option("--explicit-limit", limit, "With --explicit: the most transitions an expanded walk may have")
      ->capture_default_str();
}

support::Json ExplicitOption::walk(const Machine& m, const Witness& w) const {
  return walk_to_json(m, expand(w, limit, "--explicit-limit"));
}

void run_reach_fourvec(const std::string& machine, const std::string& from, const std::string& to, bool json) {
  const Machine m = read_machine(machine);
  const Configuration s = parse_configuration(m, from, "--from"), t = parse_configuration(m, to, "--to");
  const FourVecResult r = reach_fourvec(m, s, t, machine);
  if (json) return print_json(fourvec_result_to_json(m, r));
  if (!r.property) {
    std::cout << r.reason << "\n";
    return;
  }
  std::cout << r.reason << ", d_obs " << r.d_obs << ", d_Delta " << r.d_delta << ", Delta " << r.delta.get_str() << ", "
            << r.seconds << " s\n";
  if (r.witness)
    std::cout << "witness: walk of " << r.witness->walk.size() << " transitions, " << r.witness->cycles.size()
              << " counted cycles, expanded length " << r.witness->expanded_length().get_str()
              << " (replayed against the guards)\n";
}

void add_automata_ii_commands(CLI::App& root) {
  CLI::App* cm = nullptr;
  try {
    cm = root.get_subcommand("2cm");
  } catch (const CLI::OptionNotFound&) {
    cm = root.add_subcommand("2cm", "2-counter machines (Chapter 2)");
    cm->require_subcommand(1);
  }

  auto u = std::make_shared<UturnOptions>();
  CLI::App* uturn = cm->add_subcommand("uturn", "Does the machine have the U-turn property? (Def. 2.2.4)");
  uturn->add_option("machine", u->machine, "Machine JSON")->required();
  uturn->add_option("--involution", u->involution, "JSON {state: image}; default: the file's \"uturn\" key, else a search");
  uturn->add_flag("--json", u->json, "Print the answer as JSON");
  u->explicit_walk.add_to(*uturn);
  uturn->callback([u] { run_uturn(*u); });

  auto v = std::make_shared<UniversalOptions>();
  CLI::App* universal = cm->add_subcommand("universal", "Is every configuration reachable from (q0,0,0)? (Thm 2.2.2, App. A)");
  universal->add_option("machine", v->machine, "Machine JSON")->required();
  universal->add_option("--from", v->from, "The initial state q0")->required();
  universal->add_option("--involution", v->involution, "JSON {state: image}; default: the file's \"uturn\" key, else a search");
  universal->add_option("--witness", v->witness, "A target x,y (at q0) or q,x,y: print a compressed witness");
  universal->add_option("-o,--output", v->output, "With --witness: also write the witness JSON here");
  universal->add_flag("--json", v->json, "Print the answer as JSON");
  v->explicit_walk.add_to(*universal);
  universal->callback([v] { run_universal(*v); });

  auto f = std::make_shared<FromMinskyOptions>();
  CLI::App* from_minsky = cm->add_subcommand("from-minsky", "Minsky program -> machine with zero-test guards (Thm 2.3.1)");
  from_minsky->add_option("program", f->program, "Minsky program JSON")->required();
  from_minsky->add_option("-o,--output", f->output, "Guarded machine JSON")->required();
  from_minsky->add_flag("--json", f->json, "Print a summary as JSON");
  from_minsky->callback([f] { run_from_minsky(*f); });

  auto r = std::make_shared<RunOptions>();
  CLI::App* run = cm->add_subcommand("run", "Run a guarded machine (or a Minsky program) step by step");
  run->add_option("machine", r->machine, "Guarded machine JSON, or Minsky program JSON")->required();
  run->add_option("--from", r->from, "Start configuration q,x,y (label,x,y for a program)")->required();
  run->add_option("--steps", r->steps, "Largest number of steps (the whole trace is kept: at most 10^6)")
      ->check(CLI::Range(std::uint64_t{0}, std::uint64_t{1000000}))
      ->capture_default_str();
  run->add_flag("--json", r->json, "Print the trace as JSON");
  run->callback([r] { run_run(*r); });
}

}  // namespace footlab::experiments
