#include "automata/reach_smt.hpp"

#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>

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

// The wall-clock limit: a thread that sleeps until the deadline or until the query ends,
// whichever comes first, and interrupts Z3's context at the deadline. The destructor wakes and
// joins it, so no thread outlives the query; declared after the context, it is destroyed first.
class Watchdog {
 public:
  Watchdog(z3::context& ctx, double seconds) {
    if (seconds <= 0) return;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
    thread_ = std::thread([this, &ctx, deadline] {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!wake_.wait_until(lock, deadline, [this] { return done_; })) {
        fired_ = true;
        ctx.interrupt();
      }
    });
  }
  ~Watchdog() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      done_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  bool fired() {
    std::lock_guard<std::mutex> lock(mutex_);
    return fired_;
  }

 private:
  std::mutex mutex_;
  std::condition_variable wake_;
  bool done_ = false, fired_ = false;
  std::thread thread_;
};

// Z3's resource counter of the context (statistic "rlimit count"), cumulative over checks.
std::uint64_t resources_spent(const z3::solver& solver) {
  const z3::stats stats = solver.statistics();
  for (unsigned i = 0; i < stats.size(); ++i)
    if (stats.key(i) == "rlimit count")
      return stats.is_uint(i) ? stats.uint_value(i) : static_cast<std::uint64_t>(stats.double_value(i));
  return 0;
}

}  // namespace

ReachResult reach_smt(const Machine& m, const Configuration& source, const Configuration& target,
                      const SmtLimits& limits) {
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
  Watchdog watchdog(ctx, limits.time_limit);
  auto unknown = [&](std::string why) {
    result.unknown = true;
    result.unknown_reason = std::move(why);
    return result;
  };
  auto limit_reason = [&]() -> std::string {
    if (watchdog.fired()) return "time limit of " + std::to_string(limits.time_limit) + " s reached";
    if (limits.budget > 0 && result.stats.resources >= limits.budget)
      return "budget of " + std::to_string(limits.budget) + " rlimit units exhausted";
    return "";
  };
  const std::uint64_t start = resources_spent(solver);
  for (;;) {
    if (std::string why = limit_reason(); !why.empty()) return unknown(why);
    ++result.stats.solver_rounds;
    if (limits.budget > 0) {
      z3::params p(ctx);
      p.set("rlimit", static_cast<unsigned>(std::min<std::uint64_t>(limits.budget - result.stats.resources, UINT32_MAX)));
      solver.set(p);
    }
    z3::check_result answer = z3::unknown;
    std::vector<BigInt> counts(n);
    try {
      answer = solver.check();
      result.stats.resources = resources_spent(solver) - start;
      if (answer == z3::unsat) return result;
      if (answer == z3::unknown) {
        const std::string why = limit_reason();
        return unknown(why.empty() ? "Z3 answered unknown (" + solver.reason_unknown() + ")" : why);
      }
      const z3::model model = solver.get_model();
      for (TransitionId t = 0; t < n; ++t) {
        const z3::expr v = model.eval(count[static_cast<unsigned>(t)], true);
        std::string text;
        ensure(v.is_numeral(text), "reach_smt: non-numeral count in Z3's model");
        counts[t] = BigInt(text);
      }
    } catch (const z3::exception& e) {
      // An interruption may surface as an exception of the API call in progress.
      if (watchdog.fired()) return unknown(limit_reason());
      throw InternalError(std::string("reach_smt: Z3: ") + e.msg());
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
