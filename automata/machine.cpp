#include "automata/machine.hpp"

#include "support/error.hpp"
#include "support/files.hpp"

namespace footlab::automata {

StateId Machine::add_state(const std::string& name, const std::string& where) {
  if (name.empty()) throw InputError(where, "empty state name");
  if (index_.count(name)) throw InputError(where, "duplicate state name '" + name + "'");
  index_.emplace(name, names_.size());
  names_.push_back(name);
  return names_.size() - 1;
}

TransitionId Machine::add_transition(StateId from, BigInt dx, BigInt dy, StateId to) {
  ensure(from < names_.size() && to < names_.size(), "add_transition: unknown state id");
  transitions_.push_back(Transition{from, to, std::move(dx), std::move(dy)});
  return transitions_.size() - 1;
}

std::optional<StateId> Machine::find_state(const std::string& name) const {
  auto it = index_.find(name);
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::vector<TransitionId>> Machine::outgoing() const {
  std::vector<std::vector<TransitionId>> out(names_.size());
  for (TransitionId t = 0; t < transitions_.size(); ++t) out[transitions_[t].from].push_back(t);
  return out;
}

namespace {
StateId state_of(const Machine& m, const support::JsonField& f) {
  if (!f.json().is_string()) f.fail("expected a state name (string), found " + std::string(f.json().type_name()));
  const std::string name = f.as_string();
  auto q = m.find_state(name);
  if (!q) f.fail("unknown state '" + name + "'");
  return *q;
}
}  // namespace

Machine machine_from_json(const support::JsonField& root) {
  root.expect_keys({"states", "transitions", "uturn", "guards"});
  Machine m;
  const support::JsonField states = root["states"];
  const size_t n = states.expect_array(1);
  for (size_t i = 0; i < n; ++i) {
    const support::JsonField s = states[i];
    if (!s.json().is_string()) s.fail("expected a state name (string)");
    m.add_state(s.as_string(), s.where());
  }
  const support::JsonField transitions = root["transitions"];
  const size_t k = transitions.size();
  for (size_t i = 0; i < k; ++i) {
    const support::JsonField t = transitions[i];
    if (t.size() != 4) t.fail("expected [from, x, y, to] (4 elements), found " + std::to_string(t.size()));
    const StateId from = state_of(m, t[0]);
    BigInt dx = t[1].as_bigint();
    BigInt dy = t[2].as_bigint();
    const StateId to = state_of(m, t[3]);
    m.add_transition(from, std::move(dx), std::move(dy), to);
  }
  if (auto u = root.find("uturn")) {
    u->expect_object();
    std::vector<std::optional<StateId>> map(m.state_count());
    for (auto it = u->json().begin(); it != u->json().end(); ++it) {
      const support::JsonField value = (*u)[it.key()];
      auto q = m.find_state(it.key());
      if (!q) value.fail("unknown state '" + it.key() + "'");
      map[*q] = state_of(m, value);
    }
    std::vector<StateId> total(m.state_count());
    for (StateId q = 0; q < m.state_count(); ++q) {
      if (!map[q]) u->fail("no U-turn image for state '" + m.state_name(q) + "'");
      total[q] = *map[q];
    }
    m.uturn = std::move(total);
  }
  if (auto g = root.find("guards")) m.guards = g->json();
  return m;
}

Machine read_machine(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  return machine_from_json(support::JsonField(doc, support::json_root_name(path)));
}

support::Json machine_to_json(const Machine& m) {
  support::Json doc = support::Json::object();
  doc["states"] = m.state_names();
  support::Json ts = support::Json::array();
  for (const Transition& t : m.transitions())
    ts.push_back({m.state_name(t.from), support::to_string(t.dx), support::to_string(t.dy), m.state_name(t.to)});
  doc["transitions"] = std::move(ts);
  if (m.uturn) {
    support::Json u = support::Json::object();
    for (StateId q = 0; q < m.state_count(); ++q) u[m.state_name(q)] = m.state_name((*m.uturn)[q]);
    doc["uturn"] = std::move(u);
  }
  if (!m.guards.is_null()) doc["guards"] = m.guards;
  return doc;
}

void write_machine(const std::filesystem::path& path, const Machine& machine) {
  support::write_file_atomic(path, machine_to_json(machine).dump(1) + "\n");
}

Configuration parse_configuration(const Machine& m, const std::string& text, const std::string& where) {
  const size_t c2 = text.rfind(',');
  const size_t c1 = c2 == std::string::npos || c2 == 0 ? std::string::npos : text.rfind(',', c2 - 1);
  if (c1 == std::string::npos) throw InputError(where, "expected 'state,x,y', found '" + text + "'");
  const std::string name = text.substr(0, c1);
  auto q = m.find_state(name);
  if (!q) throw InputError(where, "unknown state '" + name + "'");
  auto x = support::parse_bigint(text.substr(c1 + 1, c2 - c1 - 1));
  auto y = support::parse_bigint(text.substr(c2 + 1));
  if (!x || !y) throw InputError(where, "counters must be decimal integers in 'state,x,y', found '" + text + "'");
  return Configuration{*q, *x, *y};
}

std::string format_configuration(const Machine& m, const Configuration& c) {
  return m.state_name(c.state) + "," + support::to_string(c.x) + "," + support::to_string(c.y);
}

support::Json configuration_to_json(const Machine& m, const Configuration& c) {
  return support::Json::array({m.state_name(c.state), support::to_string(c.x), support::to_string(c.y)});
}

Configuration configuration_from_json(const Machine& m, const support::JsonField& f) {
  if (f.size() != 3) f.fail("expected [state, x, y]");
  return Configuration{state_of(m, f[0]), f[1].as_bigint(), f[2].as_bigint()};
}

}  // namespace footlab::automata
