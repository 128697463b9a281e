#include "automata/universal_obstruction.hpp"

#include "automata/unreachability_check.hpp"
#include "support/error.hpp"

namespace footlab::automata {

std::vector<UnreachableConfiguration> unreachable_examples(const Machine& m, const UniversalResult& r,
                                                           std::size_t max_examples) {
  ensure(!r.universal, "unreachable_examples: the machine is universal");
  std::vector<UnreachableConfiguration> out;
  const Configuration source{r.source, 0, 0};
  if (r.failed_step == UniversalStep::unreachable_state) {
    std::vector<char> seen(m.state_count(), 0);
    std::vector<StateId> queue{r.source};
    seen[r.source] = 1;
    const auto next = m.outgoing();
    for (std::size_t h = 0; h < queue.size(); ++h)
      for (TransitionId t : next[queue[h]])
        if (!seen[m.transition(t).to]) seen[m.transition(t).to] = 1, queue.push_back(m.transition(t).to);
    for (StateId q = 0; q < m.state_count() && out.size() < max_examples; ++q) {
      if (seen[q]) continue;
      UnreachableConfiguration u{Configuration{q, 0, 0}, "no path of the graph from " + m.state_name(r.source), {}, false};
      u.certificate = UnreachabilityCertificate{0, 0, 2, std::vector<std::optional<BigInt>>(m.state_count())};
      u.certified = check_unreachability(m, source, u.target, *u.certificate).ok;
      out.push_back(std::move(u));
    }
    return out;
  }
  for (int u = -2; u <= 2 && out.size() < max_examples; ++u)
    for (int v = -2; v <= 2 && out.size() < max_examples; ++v) {
      if (u == 0 && v == 0) continue;
      ReachQuery q{&m, source, Configuration{r.source, u, v}};
      const ReachResult res = reach(q);
      if (res.reachable || res.unknown) continue;
      UnreachableConfiguration c{q.target, r.reason, res.certificate, false};
      if (c.certificate) {
        c.certified = check_unreachability(m, source, c.target, *c.certificate).ok;
        c.why += "; invariant " + c.certificate->alpha.get_str() + " x + " + c.certificate->beta.get_str() +
                 " y - phi(q) mod " + c.certificate->modulus.get_str();
      } else {
        c.why += "; Z3 unsat of the Parikh encoding (no certificate)";
      }
      out.push_back(std::move(c));
    }
  return out;
}

}  // namespace footlab::automata
