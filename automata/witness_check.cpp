#include "automata/witness_check.hpp"

namespace footlab::automata {

namespace {
WitnessCheck failed(std::string why) { return WitnessCheck{false, std::move(why)}; }
}  // namespace

WitnessCheck check_witness(const Machine& m, const Configuration& source, const Configuration& target,
                           const Witness& w) {
  const auto& ts = m.transitions();
  // The state at every position of the walk, and the displacement of the walk.
  std::vector<StateId> state_at{source.state};
  BigInt x = source.x, y = source.y;
  for (size_t i = 0; i < w.walk.size(); ++i) {
    if (w.walk[i] >= ts.size()) return failed("walk[" + std::to_string(i) + "]: no such transition");
    const Transition& t = ts[w.walk[i]];
    if (t.from != state_at.back()) return failed("walk[" + std::to_string(i) + "]: does not start where the walk is");
    x += t.dx;
    y += t.dy;
    state_at.push_back(t.to);
  }
  if (state_at.back() != target.state) return failed("walk: ends in the wrong state");
  size_t previous = 0;
  for (size_t k = 0; k < w.cycles.size(); ++k) {
    const CycleInsertion& c = w.cycles[k];
    const std::string where = "cycles[" + std::to_string(k) + "]";
    if (c.position >= state_at.size()) return failed(where + ": position out of range");
    if (c.position < previous) return failed(where + ": positions not sorted");
    previous = c.position;
    if (c.repetitions < 1) return failed(where + ": repetition count below 1");
    if (c.cycle.empty()) return failed(where + ": empty cycle");
    StateId at = state_at[c.position];
    BigInt cx = 0, cy = 0;
    for (size_t i = 0; i < c.cycle.size(); ++i) {
      if (c.cycle[i] >= ts.size()) return failed(where + ".cycle[" + std::to_string(i) + "]: no such transition");
      const Transition& t = ts[c.cycle[i]];
      if (t.from != at) return failed(where + ".cycle[" + std::to_string(i) + "]: does not start where the cycle is");
      cx += t.dx;
      cy += t.dy;
      at = t.to;
    }
    if (at != state_at[c.position]) return failed(where + ": not closed");
    x += c.repetitions * cx;
    y += c.repetitions * cy;
  }
  if (x != target.x || y != target.y) return failed("counters end at (" + x.get_str() + ", " + y.get_str() + ")");
  return WitnessCheck{true, ""};
}

}  // namespace footlab::automata
