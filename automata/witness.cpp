#include "automata/witness.hpp"

#include <map>
#include <tuple>

#include "support/error.hpp"
#include "support/json.hpp"

namespace footlab::automata {

BigInt Witness::expanded_length() const {
  BigInt length = static_cast<unsigned long>(walk.size());
  for (const CycleInsertion& c : cycles) length += c.repetitions * static_cast<unsigned long>(c.cycle.size());
  return length;
}

Witness witness_of_walk(std::vector<TransitionId> walk) { return Witness{std::move(walk), {}}; }

void append(Witness& first, const Witness& second) {
  const std::size_t shift = first.walk.size();
  first.walk.insert(first.walk.end(), second.walk.begin(), second.walk.end());
  for (const CycleInsertion& c : second.cycles)
    first.cycles.push_back(CycleInsertion{c.position + shift, c.cycle, c.repetitions});
}

Witness involute(const Witness& w, const std::vector<TransitionId>& image) {
  auto map = [&](const std::vector<TransitionId>& path) {
    std::vector<TransitionId> out;
    out.reserve(path.size());
    for (TransitionId t : path) out.push_back(image.at(t));
    return out;
  };
  Witness out{map(w.walk), {}};
  for (const CycleInsertion& c : w.cycles) out.cycles.push_back(CycleInsertion{c.position, map(c.cycle), c.repetitions});
  return out;
}

Witness repeat(const Witness& closed, const BigInt& k) {
  ensure(k >= 1, "repeat: a repetition count below 1");
  Witness out{closed.walk, {}};
  if (k > 1 && !closed.walk.empty()) out.cycles.push_back(CycleInsertion{0, closed.walk, k - 1});
  for (const CycleInsertion& c : closed.cycles) out.cycles.push_back(CycleInsertion{c.position, c.cycle, c.repetitions * k});
  return out;
}

std::vector<TransitionId> expand(const Witness& w, std::uint64_t max_length, const std::string& what) {
  const BigInt length = w.expanded_length();
  if (length > BigInt(static_cast<unsigned long>(max_length)))
    throw InputError(what, "the path has " + length.get_str() + " transitions, more than the " +
                               std::to_string(max_length) + " that an explicit walk may hold");
  std::vector<TransitionId> out;
  out.reserve(length.get_ui());
  std::size_t next_cycle = 0;
  for (std::size_t p = 0; p <= w.walk.size(); ++p) {
    for (; next_cycle < w.cycles.size() && w.cycles[next_cycle].position == p; ++next_cycle) {
      const CycleInsertion& c = w.cycles[next_cycle];
      for (unsigned long r = 0; r < c.repetitions.get_ui(); ++r) out.insert(out.end(), c.cycle.begin(), c.cycle.end());
    }
    if (p < w.walk.size()) out.push_back(w.walk[p]);
  }
  return out;
}

namespace {
support::Json transitions_to_json(const Machine& m, const std::vector<TransitionId>& ids) {
  support::Json out = support::Json::array();
  for (TransitionId id : ids) {
    const Transition& t = m.transition(id);
    out.push_back({m.state_name(t.from), support::to_string(t.dx), support::to_string(t.dy), m.state_name(t.to)});
  }
  return out;
}

using Key = std::tuple<StateId, std::string, std::string, StateId>;

std::vector<TransitionId> transitions_from_json(const Machine& m, const std::map<Key, TransitionId>& lookup,
                                                const support::JsonField& list) {
  std::vector<TransitionId> ids;
  const size_t n = list.size();
  for (size_t i = 0; i < n; ++i) {
    const support::JsonField t = list[i];
    if (t.size() != 4) t.fail("expected [from, x, y, to]");
    auto state = [&](const support::JsonField& f) {
      auto q = m.find_state(f.as_string());
      if (!q) f.fail("unknown state '" + f.as_string() + "'");
      return *q;
    };
    const Key key{state(t[0]), support::to_string(t[1].as_bigint()), support::to_string(t[2].as_bigint()), state(t[3])};
    auto it = lookup.find(key);
    if (it == lookup.end()) t.fail("transition not in the machine");
    ids.push_back(it->second);
  }
  return ids;
}
}  // namespace

support::Json walk_to_json(const Machine& m, const std::vector<TransitionId>& walk) { return transitions_to_json(m, walk); }

support::Json witness_to_json(const Machine& m, const Witness& w) {
  support::Json cycles = support::Json::array();
  for (const CycleInsertion& c : w.cycles)
    cycles.push_back({{"at", c.position}, {"repeat", support::to_string(c.repetitions)},
                      {"cycle", transitions_to_json(m, c.cycle)}});
  return {{"walk", transitions_to_json(m, w.walk)}, {"cycles", std::move(cycles)},
          {"expanded_length", support::to_string(w.expanded_length())}};
}

Witness witness_from_json(const Machine& m, const support::JsonField& f) {
  f.expect_keys({"walk", "cycles", "expanded_length"});
  std::map<Key, TransitionId> lookup;
  for (TransitionId id = 0; id < m.transition_count(); ++id) {
    const Transition& t = m.transition(id);
    lookup.emplace(Key{t.from, support::to_string(t.dx), support::to_string(t.dy), t.to}, id);
  }
  Witness w;
  w.walk = transitions_from_json(m, lookup, f["walk"]);
  const support::JsonField cycles = f["cycles"];
  for (size_t i = 0; i < cycles.size(); ++i) {
    const support::JsonField c = cycles[i];
    c.expect_keys({"at", "repeat", "cycle"});
    const std::int64_t at = c["at"].as_int64();
    if (at < 0) c["at"].fail("negative position");
    w.cycles.push_back(CycleInsertion{static_cast<std::size_t>(at), transitions_from_json(m, lookup, c["cycle"]),
                                      c["repeat"].as_bigint()});
  }
  return w;
}

Witness read_witness(const Machine& m, const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, support::json_root_name(path));
  return witness_from_json(m, root.has("walk") ? root : root["witness"]);
}

}  // namespace footlab::automata
