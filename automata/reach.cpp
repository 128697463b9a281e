#include "automata/reach.hpp"

#include <chrono>

#include "automata/reach_bfs.hpp"
#include "automata/reach_smt.hpp"
#include "automata/witness_check.hpp"
#include "support/error.hpp"

namespace footlab::automata {

std::string to_string(Engine engine) { return engine == Engine::smt ? "smt" : "bfs"; }

Engine parse_engine(const std::string& text, const std::string& where) {
  if (text == "smt") return Engine::smt;
  if (text == "bfs") return Engine::bfs;
  throw InputError(where, "unknown engine '" + text + "' (expected smt or bfs)");
}

ReachResult reach(const ReachQuery& query) {
  ensure(query.machine != nullptr, "reach: query without a machine");
  const Machine& m = *query.machine;
  ensure(query.source.state < m.state_count() && query.target.state < m.state_count(), "reach: unknown state");
  const auto start = std::chrono::steady_clock::now();
  ensure(query.engine == Engine::smt || (query.budget == 0 && query.time_limit == 0),
         "reach: a budget or time limit for an engine other than smt");
  ReachResult result = query.engine == Engine::smt
                           ? reach_smt(m, query.source, query.target, SmtLimits{query.budget, query.time_limit})
                           : reach_bfs(m, query.source, query.target, query.box, query.max_configurations);
  result.stats.engine = query.engine;
  ensure(result.reachable == result.witness.has_value(), "reach: witness present iff reachable");
  ensure(!result.unknown || (!result.reachable && !result.certificate), "reach: an unknown answer with a certificate");
  // Without a limit the engine must decide: callers that set none never see unknown.
  ensure(!result.unknown || query.budget > 0 || query.time_limit > 0,
         [&] { return "reach: Z3 answered unknown without a limit (" + result.unknown_reason + ")"; });
  if (result.certificate) {
    ensure(!result.reachable, "reach: a certificate of unreachability on a reachable answer");
    const CertificateCheck check = check_unreachability(m, query.source, query.target, *result.certificate);
    ensure(check.ok, [&] { return "reach: unreachability certificate failed its check: " + check.failure; });
  }
  if (result.witness) {
    const WitnessCheck check = check_witness(m, query.source, query.target, *result.witness);
    ensure(check.ok, [&] { return "reach (" + to_string(query.engine) + "): witness failed its replay: " + check.failure; });
  }
  result.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

std::string answer_text(const ReachResult& r) {
  return r.unknown ? "unknown" : r.reachable ? "reachable" : "unreachable";
}

support::Json reach_result_to_json(const Machine& m, const ReachQuery& q, const ReachResult& r) {
  support::Json stats = {{"solver_rounds", r.stats.solver_rounds}, {"cuts", r.stats.cuts},
                         {"configurations", r.stats.configurations}, {"resources", r.stats.resources}};
  support::Json doc = {{"answer", answer_text(r)},
                       {"reachable", r.unknown ? support::Json(nullptr) : support::Json(r.reachable)},
                       {"engine", to_string(r.stats.engine)},
                       {"from", configuration_to_json(m, q.source)},
                       {"to", configuration_to_json(m, q.target)},
                       {"witness", r.witness ? witness_to_json(m, *r.witness) : support::Json(nullptr)},
                       {"certificate", r.certificate ? certificate_to_json(m, *r.certificate) : support::Json(nullptr)},
                       {"method", r.stats.method},
                       {"seconds", r.stats.seconds},
                       {"stats", stats}};
  if (q.engine == Engine::bfs) doc["box"] = q.box;
  if (q.budget > 0) doc["budget"] = q.budget;
  if (q.time_limit > 0) doc["time_limit"] = q.time_limit;
  if (r.unknown) doc["unknown_reason"] = r.unknown_reason;
  return doc;
}

}  // namespace footlab::automata
