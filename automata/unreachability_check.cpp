#include "automata/unreachability_check.hpp"

#include <deque>

namespace footlab::automata {

namespace {
std::vector<char> closure(const Machine& m, StateId start, bool forward) {
  std::vector<std::vector<StateId>> next(m.state_count());
  for (const Transition& t : m.transitions()) {
    if (forward) next[t.from].push_back(t.to);
    else next[t.to].push_back(t.from);
  }
  std::vector<char> seen(m.state_count(), 0);
  std::deque<StateId> queue{start};
  seen[start] = 1;
  while (!queue.empty()) {
    const StateId q = queue.front();
    queue.pop_front();
    for (StateId r : next[q])
      if (!seen[r]) seen[r] = 1, queue.push_back(r);
  }
  return seen;
}

bool congruent(const BigInt& a, const BigInt& b, const BigInt& m) {
  const BigInt d = a - b;
  return mpz_divisible_p(d.get_mpz_t(), m.get_mpz_t()) != 0;
}
}  // namespace

CertificateCheck check_unreachability(const Machine& m, const Configuration& source, const Configuration& target,
                                      const UnreachabilityCertificate& c) {
  if (c.modulus < 2) return {false, "modulus below 2"};
  if (c.potential.size() != m.state_count()) return {false, "one potential slot per state expected"};
  const std::vector<char> from_source = closure(m, source.state, true);
  const std::vector<char> to_target = closure(m, target.state, false);
  if (!from_source[target.state]) return {true, ""};  // no path of the graph at all
  auto relevant = [&](StateId q) { return from_source[q] && to_target[q]; };
  for (StateId q = 0; q < m.state_count(); ++q)
    if (relevant(q) && !c.potential[q]) return {false, "no potential for state '" + m.state_name(q) + "'"};
  for (TransitionId id = 0; id < m.transition_count(); ++id) {
    const Transition& t = m.transition(id);
    if (!relevant(t.from) || !relevant(t.to)) continue;
    if (!congruent(c.alpha * t.dx + c.beta * t.dy, *c.potential[t.to] - *c.potential[t.from], c.modulus))
      return {false, "transition " + std::to_string(id) + " breaks the invariant"};
  }
  const BigInt lhs = c.alpha * (target.x - source.x) + c.beta * (target.y - source.y);
  if (congruent(lhs, *c.potential[target.state] - *c.potential[source.state], c.modulus))
    return {false, "the target satisfies the invariant"};
  return {true, ""};
}

support::Json certificate_to_json(const Machine& m, const UnreachabilityCertificate& c) {
  support::Json phi = support::Json::object();
  for (StateId q = 0; q < m.state_count(); ++q)
    if (c.potential[q]) phi[m.state_name(q)] = support::to_string(*c.potential[q]);
  return {{"alpha", support::to_string(c.alpha)}, {"beta", support::to_string(c.beta)},
          {"modulus", support::to_string(c.modulus)}, {"potential", phi}};
}

}  // namespace footlab::automata
