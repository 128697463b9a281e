// Claims thm-2.3.2 (the App. B procedure agrees with a large-box BFS on random machines with
// finite guards) and thm-2.3.3 (the App. C loops exist and replay at every state).
#include <algorithm>

#include "automata/claims_ii.hpp"
#include "automata/four_vectors.hpp"
#include "automata/four_vectors_box.hpp"
#include "automata/uturn_random.hpp"
#include "automata/witness_check.hpp"
#include "support/csv.hpp"
#include "support/error.hpp"
#include "support/figure.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"

namespace footlab::automata {

namespace {
// A strongly connected U-turn machine with two non-collinear transitions (retried until so).
RandomUturnMachine random_app_c_machine(support::Rng& rng, std::size_t max_states, std::int64_t max_weight,
                                        Obstruction obstruction = Obstruction::none) {
  for (;;) {
    RandomUturnSpec spec;
    spec.obstruction = obstruction;
    spec.states = 2 + rng.below(max_states - 1);
    spec.transitions = 2 + rng.below(4);
    spec.max_weight = max_weight;
    spec.direct_uturn_probability = 0.7;
    RandomUturnMachine rm = random_uturn_machine(spec, rng);
    const Machine& m = rm.machine;
    for (TransitionId a = 0; a < m.transition_count(); ++a)
      for (TransitionId b = a + 1; b < m.transition_count(); ++b) {
        const Transition &s = m.transition(a), &t = m.transition(b);
        if (sgn(BigInt(s.dx * t.dy - s.dy * t.dx)) != 0) return rm;
      }
  }
}

std::int64_t between(support::Rng& rng, std::int64_t lo, std::int64_t hi) { return rng.between(lo, hi); }

struct DecisionRow {
  std::size_t states = 0, transitions = 0;
  int app_b_case = 0;
  bool ours = false, bfs = false, replayed = false;
  std::int64_t d_obs = 0, d_delta = 0, radius = 0;
  std::string delta;
  double seconds = 0;
  std::string error;
};
// A row travels between the ranks of `footlab reproduce` under mpirun (support::map_items).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(DecisionRow, states, transitions, app_b_case, ours, bfs, replayed, d_obs, d_delta,
                                   radius, delta, seconds, error)

DecisionRow decide_one(std::uint64_t seed) {
  support::Rng rng(seed);
  RandomUturnMachine rm;
  FourVectorsAttempt fv;
  // A third of the machines have a lattice obstruction (x parity, or y = c x mod m), so that
  // free reachability fails for some targets.
  const std::uint64_t kind = rng.below(3);
  const Obstruction obstruction = kind == 0 ? Obstruction::parity_x : kind == 1 ? Obstruction::second_counter : Obstruction::none;
  // Machines whose App. C loops wander far (d_Delta > 24) are drawn again: they only make the
  // boxes (and the 4x baseline box) larger, not the question different.
  for (;;) {
    RandomUturnMachine candidate = random_app_c_machine(rng, 4, 1, obstruction);
    UturnPaths paths(candidate.machine, candidate.involution);
    const FourVectorsAttempt attempt = four_vectors_app_c(candidate.machine, paths);
    ensure(attempt.property.has_value(),
           [&] { return "thm-2.3.2: App. C failed on a machine meeting its hypotheses: " + attempt.reason; });
    if (attempt.property->d_delta <= 24) {
      rm = std::move(candidate);
      fv = attempt;
      break;
    }
  }
  Machine m = rm.machine;
  support::Json guards = support::Json::object();
  for (StateId q = 0; q < m.state_count(); ++q) {
    if (!rng.coin(0.7)) continue;
    support::Json points = support::Json::array();
    for (std::uint64_t k = 0, n = 1 + rng.below(8); k < n; ++k) points.push_back({between(rng, -3, 3), between(rng, -3, 3)});
    guards[m.state_name(q)] = points;
  }
  m.guards = guards;
  Guards g = machine_guards(m, "random");
  UturnPaths uturn(m, rm.involution);
  const std::int64_t R = 3 + fv.property->d_delta + 1;
  // Source and target inside or outside S(R), the target often at the end of a random walk.
  auto random_point = [&](bool inside) {
    for (;;) {
      const std::int64_t x = between(rng, -2 * R, 2 * R), y = between(rng, -2 * R, 2 * R);
      if ((std::max(std::abs(x), std::abs(y)) <= R) == inside) return std::pair{x, y};
    }
  };
  Configuration s, t;
  do {
    auto [x, y] = random_point(rng.coin(0.5));
    s = Configuration{static_cast<StateId>(rng.below(m.state_count())), x, y};
  } while (!g.allows(s));
  if (rng.coin(0.5)) {
    t = s;
    const auto out = m.outgoing();
    for (std::uint64_t k = 0, n = 5 + rng.below(60); k < n; ++k) {
      const auto& ts = out[t.state];
      if (ts.empty()) break;
      const Transition& tr = m.transition(ts[rng.below(ts.size())]);
      const Configuration next{tr.to, t.x + tr.dx, t.y + tr.dy};
      if (g.allows(next) && abs(next.x) <= 2 * R && abs(next.y) <= 2 * R) t = next;
    }
  } else {
    do {
      auto [x, y] = random_point(rng.coin(0.5));
      t = Configuration{static_cast<StateId>(rng.below(m.state_count())), x, y};
    } while (!g.allows(t));
  }
  // A quarter of the targets near the origin are walled in: every configuration one transition
  // before them is forbidden (App. B case 4 or 3 with an unreachable answer).
  if (rng.coin(0.25)) {
    const Configuration walled{static_cast<StateId>(rng.below(m.state_count())), between(rng, -2, 2), between(rng, -2, 2)};
    support::Json more = guards;
    for (const Transition& tr : m.transitions()) {
      if (tr.to != walled.state || (sgn(tr.dx) == 0 && sgn(tr.dy) == 0)) continue;
      more[m.state_name(tr.from)].push_back({BigInt(walled.x - tr.dx).get_si(), BigInt(walled.y - tr.dy).get_si()});
    }
    Machine with = m;
    with.guards = more;
    Guards g2 = machine_guards(with, "random");
    if (g2.allows(s) && g2.allows(walled) && !(s == walled)) {
      m = std::move(with);
      g = std::move(g2);
      t = walled;
    }
  }
  DecisionRow row;
  row.states = m.state_count();
  row.transitions = m.transition_count();
  try {
    const FourVecResult r = reach_fourvec(m, g, uturn, s, t);
    row.app_b_case = r.app_b_case;
    row.ours = r.reachable;
    row.replayed = r.witness && check_guarded_witness(m, g, s, t, *r.witness).ok;
    row.d_obs = r.d_obs;
    row.d_delta = r.d_delta;
    row.radius = r.radius;
    row.delta = r.delta.get_str();
    row.seconds = r.seconds;
    const BoxSearch bfs(m, g, 4 * r.radius, true, s, 200'000'000, "thm-2.3.2 baseline");
    row.bfs = bfs.visited(t);
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  return row;
}

support::ClaimResult run_decision_claim(const support::ClaimContext& ctx) {
  const std::size_t n = ctx.quick() ? 100 : 500;
  const std::vector<DecisionRow> rows = support::map_items<DecisionRow>(
      ctx, "thm-2.3.2 machines", n, [&](std::size_t i) { return decide_one(support::derive_seed(ctx.seed, i)); });
  support::CsvTable csv({"machine", "states", "transitions", "app_b_case", "fourvec", "bfs_4R", "witness_replayed",
                         "d_obs", "d_delta", "delta", "radius", "seconds"});
  std::size_t missed = 0, reachable = 0, beyond_box = 0, replayed = 0, errors = 0;
  std::array<std::size_t, 5> cases{};
  std::vector<double> d_delta, seconds;
  std::string first_error;
  for (std::size_t i = 0; i < n; ++i) {
    const DecisionRow& r = rows[i];
    if (!r.error.empty()) {
      ++errors;
      if (first_error.empty()) first_error = r.error;
      continue;
    }
    cases[r.app_b_case]++;
    reachable += r.ours;
    replayed += r.ours && r.replayed;
    missed += r.bfs && !r.ours;
    beyond_box += r.ours && !r.bfs;
    d_delta.push_back(static_cast<double>(r.d_delta));
    seconds.push_back(r.seconds);
    csv.add_row({static_cast<long long>(i), static_cast<long long>(r.states), static_cast<long long>(r.transitions),
                 static_cast<long long>(r.app_b_case), r.ours ? "reachable" : "unreachable",
                 r.bfs ? "reachable" : "not found", r.replayed ? "true" : "false", static_cast<long long>(r.d_obs),
                 static_cast<long long>(r.d_delta), r.delta, static_cast<long long>(r.radius), r.seconds});
  }
  csv.write(ctx.artifact("fourvec-decisions.csv"));
  auto quantiles = [](std::vector<double> v) {
    if (v.empty()) return support::Json(nullptr);
    std::sort(v.begin(), v.end());
    return support::Json{{"min", v.front()}, {"median", v[v.size() / 2]}, {"max", v.back()}};
  };
  support::BarChart chart;
  chart.title = "App. B cases of the random queries";
  chart.y_label = "queries";
  chart.categories = {"case 1", "case 2", "case 3", "case 4"};
  chart.groups = {{"queries", {double(cases[1]), double(cases[2]), double(cases[3]), double(cases[4])}}};
  chart.save(ctx.artifact("fourvec-cases.svg"));
  support::ClaimResult res;
  res.artifacts = {"fourvec-decisions.csv", "fourvec-cases.svg"};
  res.measured = {{"machines", n},          {"errors", errors},
                  {"reachable", reachable}, {"replayed", replayed},
                  {"bfs_found_but_unreachable", missed}, {"reachable_beyond_bfs_box", beyond_box},
                  {"cases", {cases[1], cases[2], cases[3], cases[4]}},
                  {"d_delta", quantiles(d_delta)}, {"seconds", quantiles(seconds)}};
  res.ours = std::to_string(n - errors - missed) + "/" + std::to_string(n) + " decisions consistent with BFS in S(4R), " +
             std::to_string(replayed) + "/" + std::to_string(reachable) + " witnesses replay against the guards";
  res.comparisons = {
      {"BFS finds a path, procedure says unreachable", "never (Thm 2.3.2)", std::to_string(missed)},
      {"reachable witnesses replayed against the guards", "-", std::to_string(replayed) + "/" + std::to_string(reachable)},
      {"reachable only through paths leaving S(4R)", "-", std::to_string(beyond_box)},
      {"cases 1/2/3/4 of App. B", "-",
       std::to_string(cases[1]) + "/" + std::to_string(cases[2]) + "/" + std::to_string(cases[3]) + "/" + std::to_string(cases[4])}};
  if (errors == 0 && missed == 0 && replayed == reachable) {
    res.verdict = support::Verdict::reproduced;
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = std::to_string(missed) + " contradictions, " + std::to_string(reachable - replayed) +
                 " witnesses not replayed, " + std::to_string(errors) + " errors" +
                 (first_error.empty() ? "" : " (first: " + first_error + ")");
  }
  res.details = "Random strongly connected U-turn machines (weights in [-1, 1]) with finite obstacles in S(3); the "
                "Four-Vectors loops are built as in App. C, then App. B decides reachability (boxes searched "
                "exhaustively, Lemma B.0.1 outside, free reachability on the residue graph Q x (Z/|Delta|)^2). The "
                "baseline is a BFS over the allowed configurations of S(4R), R = d_obs + d_Delta + 1.";
  return res;
}

struct LoopRow {
  std::size_t states = 0;
  std::size_t loops = 0, replayed = 0;
  std::size_t longest = 0;
  std::string error;
};

LoopRow loops_one(std::uint64_t seed) {
  support::Rng rng(seed);
  const RandomUturnMachine rm = random_app_c_machine(rng, 6, 2);
  const Machine& m = rm.machine;
  LoopRow row;
  row.states = m.state_count();
  try {
    UturnPaths uturn(m, rm.involution);
    const FourVectorsAttempt a = four_vectors_app_c(m, uturn);
    if (!a.property) {
      row.error = a.reason;
      return row;
    }
    const FourVectors& fv = *a.property;
    const BigInt D = fv.delta;
    const BigInt want[8][2] = {{fv.ux, fv.uy}, {-fv.ux, -fv.uy}, {fv.vx, fv.vy}, {-fv.vx, -fv.vy},
                               {D, 0},         {-D, 0},          {0, D},         {0, -D}};
    for (StateId h = 0; h < m.state_count(); ++h)
      for (int k = 0; k < 8; ++k) {
        const Path& p = k < 4 ? fv.loops[h][k] : fv.delta_loops[h][k - 4];
        ++row.loops;
        row.longest = std::max(row.longest, p.size());
        row.replayed += check_witness(m, Configuration{h, 0, 0}, Configuration{h, want[k][0], want[k][1]}, Witness{p, {}}).ok;
      }
  } catch (const std::exception& e) {
    row.error = e.what();
  }
  return row;
}

support::ClaimResult run_app_c_claim(const support::ClaimContext& ctx) {
  const std::size_t n = ctx.quick() ? 100 : 1000;
  std::vector<LoopRow> rows(n);
  support::parallel_for(n, ctx.jobs, [&](std::size_t i) { rows[i] = loops_one(support::derive_seed(ctx.seed, i)); });
  support::CsvTable csv({"machine", "states", "loops", "replayed", "longest_loop", "error"});
  std::size_t loops = 0, replayed = 0, failures = 0;
  std::string first;
  for (std::size_t i = 0; i < n; ++i) {
    const LoopRow& r = rows[i];
    loops += r.loops;
    replayed += r.replayed;
    if (!r.error.empty()) {
      ++failures;
      if (first.empty()) first = r.error;
    }
    csv.add_row({static_cast<long long>(i), static_cast<long long>(r.states), static_cast<long long>(r.loops),
                 static_cast<long long>(r.replayed), static_cast<long long>(r.longest), r.error});
  }
  csv.write(ctx.artifact("app-c-loops.csv"));
  support::ClaimResult res;
  res.artifacts = {"app-c-loops.csv"};
  res.measured = {{"machines", n}, {"loops", loops}, {"replayed", replayed}, {"failures", failures}};
  res.ours = std::to_string(replayed) + "/" + std::to_string(loops) + " loops replay on " + std::to_string(n) + " machines";
  res.comparisons = {{"h ->* h with (+-2x, +-2y), (+-2z, +-2t) at every state", "exist (Thm 2.3.3, Fig. C.1)",
                      std::to_string(replayed) + "/" + std::to_string(loops) + " replay"},
                     {"machines where the construction failed", "0", std::to_string(failures)}};
  if (failures == 0 && replayed == loops) {
    res.verdict = support::Verdict::reproduced;
  } else {
    res.verdict = support::Verdict::failed;
    res.reason = std::to_string(loops - replayed) + " loops do not replay, " + std::to_string(failures) +
                 " constructions failed" + (first.empty() ? "" : " (first: " + first + ")");
  }
  res.details = "Random strongly connected U-turn machines (2-8 states, weights in [-3, 3]) with two non-collinear "
                "transitions. At every state, the four loops of App. C (Fig. C.1) and the four Delta loops of App. B "
                "are replayed by the independent checker from (h, 0, 0).";
  return res;
}
}  // namespace

support::Claim fourvec_decision_claim() {
  return {"thm-2.3.2", "§2.3.2, Thm 2.3.2, App. B", "reachability with finite guards",
          "With the Four-Vectors property, reachability among finite obstacles is decidable (the 4 cases of App. B)",
          run_decision_claim};
}

support::Claim app_c_claim() {
  return {"thm-2.3.3", "§2.3.2, Thm 2.3.3, App. C", "U-turns give the Four-Vectors property",
          "Strongly connected + two non-collinear transitions + U-turn property => Four-Vectors property",
          run_app_c_claim};
}

}  // namespace footlab::automata
