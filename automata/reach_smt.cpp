#include "automata/reach_smt.hpp"

#include <deque>
#include <functional>

#include <z3++.h>

#include "automata/lattice_reach.hpp"
#include "automata/parikh_witness.hpp"
#include "support/error.hpp"

namespace footlab::automata {

namespace {

z3::expr big_constant(z3::context& ctx, const BigInt& v) { return ctx.int_val(v.get_str().c_str()); }

z3::expr sum_of(z3::context& ctx, const z3::expr_vector& terms) {
  return terms.empty() ? ctx.int_val(0) : z3::sum(terms);
}

// States reached from `source` over transitions with a positive count.
std::vector<char> reached_from(const Machine& m, StateId source, const std::vector<std::vector<TransitionId>>& out,
                               const std::vector<BigInt>& counts) {
  std::vector<char> seen(m.state_count(), 0);
  std::deque<StateId> queue{source};
  seen[source] = 1;
  while (!queue.empty()) {
    const StateId q = queue.front();
    queue.pop_front();
    for (TransitionId t : out[q])
      if (counts[t] > 0 && !seen[m.transition(t).to]) {
        seen[m.transition(t).to] = 1;
        queue.push_back(m.transition(t).to);
      }
  }
  return seen;
}

// Weakly connected components (state sets) of the used transitions not reached from the source.
std::vector<std::vector<StateId>> unreached_components(const Machine& m, const std::vector<char>& reached,
                                                       const std::vector<BigInt>& counts) {
  std::vector<size_t> parent(m.state_count());
  for (size_t i = 0; i < parent.size(); ++i) parent[i] = i;
  std::function<size_t(size_t)> find = [&](size_t i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
  std::vector<char> used(m.state_count(), 0);
  for (TransitionId t = 0; t < m.transition_count(); ++t) {
    const Transition& tr = m.transition(t);
    if (counts[t] > 0 && !reached[tr.from]) {
      used[tr.from] = used[tr.to] = 1;
      parent[find(tr.from)] = find(tr.to);
    }
  }
  std::vector<std::vector<StateId>> components;
  std::vector<long> slot(m.state_count(), -1);
  for (StateId q = 0; q < m.state_count(); ++q) {
    if (!used[q]) continue;
    const size_t root = find(q);
    if (slot[root] < 0) {
      slot[root] = static_cast<long>(components.size());
      components.emplace_back();
    }
    components[static_cast<size_t>(slot[root])].push_back(q);
  }
  return components;
}

}  // namespace

ReachResult reach_smt(const Machine& m, const Configuration& source, const Configuration& target) {
  if (auto shortcut = reach_by_lattice(m, source, target)) {
    ReachResult result;
    result.stats.method = "lattice";
    result.reachable = shortcut->reachable;
    result.witness = std::move(shortcut->witness);
    result.certificate = std::move(shortcut->certificate);
    return result;
  }
  z3::context ctx;
  z3::solver solver(ctx);
  const size_t n = m.transition_count();
  z3::expr_vector count(ctx);
  for (TransitionId t = 0; t < n; ++t) {
    count.push_back(ctx.int_const(("c" + std::to_string(t)).c_str()));
    solver.add(count[static_cast<unsigned>(t)] >= 0);
  }
  // Flow conservation.
  std::vector<z3::expr_vector> out_terms, in_terms;
  for (StateId q = 0; q < m.state_count(); ++q) {
    out_terms.emplace_back(ctx);
    in_terms.emplace_back(ctx);
  }
  for (TransitionId t = 0; t < n; ++t) {
    out_terms[m.transition(t).from].push_back(count[static_cast<unsigned>(t)]);
    in_terms[m.transition(t).to].push_back(count[static_cast<unsigned>(t)]);
  }
  for (StateId q = 0; q < m.state_count(); ++q) {
    const int balance = (q == source.state ? 1 : 0) - (q == target.state ? 1 : 0);
    solver.add(sum_of(ctx, out_terms[q]) - sum_of(ctx, in_terms[q]) == balance);
  }
  // Counter displacement, exact for integers of any size.
  z3::expr_vector sx(ctx), sy(ctx);
  for (TransitionId t = 0; t < n; ++t) {
    const Transition& tr = m.transition(t);
    if (tr.dx != 0) sx.push_back(count[static_cast<unsigned>(t)] * big_constant(ctx, tr.dx));
    if (tr.dy != 0) sy.push_back(count[static_cast<unsigned>(t)] * big_constant(ctx, tr.dy));
  }
  solver.add(sum_of(ctx, sx) == big_constant(ctx, target.x - source.x));
  solver.add(sum_of(ctx, sy) == big_constant(ctx, target.y - source.y));

  const auto out = m.outgoing();
  ReachResult result;
  result.stats.method = "z3";
  for (;;) {
    ++result.stats.solver_rounds;
    const z3::check_result answer = solver.check();
    if (answer == z3::unsat) return result;
    ensure(answer == z3::sat, "reach_smt: Z3 answered unknown (" + solver.reason_unknown() + ")");
    const z3::model model = solver.get_model();
    std::vector<BigInt> counts(n);
    for (TransitionId t = 0; t < n; ++t) {
      const z3::expr v = model.eval(count[static_cast<unsigned>(t)], true);
      std::string text;
      ensure(v.is_numeral(text), "reach_smt: non-numeral count in Z3's model");
      counts[t] = BigInt(text);
    }
    const std::vector<char> reached = reached_from(m, source.state, out, counts);
    const auto components = unreached_components(m, reached, counts);
    if (components.empty()) {
      result.reachable = true;
      result.witness = witness_from_counts(m, source.state, target.state, counts);
      return result;
    }
    for (const auto& component : components) {
      std::vector<char> in_k(m.state_count(), 0);
      for (StateId q : component) in_k[q] = 1;
      z3::expr_vector inside(ctx), entering(ctx);
      for (TransitionId t = 0; t < n; ++t) {
        const Transition& tr = m.transition(t);
        if (in_k[tr.from] && in_k[tr.to]) inside.push_back(count[static_cast<unsigned>(t)]);
        if (!in_k[tr.from] && in_k[tr.to]) entering.push_back(count[static_cast<unsigned>(t)]);
      }
      solver.add(z3::implies(sum_of(ctx, inside) >= 1, sum_of(ctx, entering) >= 1));
      ++result.stats.cuts;
    }
  }
}

}  // namespace footlab::automata
