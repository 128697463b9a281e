#include "reductions/subset_sum.hpp"
#include "support/text.hpp"

namespace footlab::reductions {

SubsetSumReduction reduce_subset_sum(const SubsetSumInstance& instance) {
  SubsetSumReduction r;
  const size_t p = instance.items.size();
  for (size_t i = 0; i <= p; ++i) r.machine.add_state(support::numbered("q", i));
  for (size_t i = 0; i < p; ++i) {
    r.machine.add_transition(i, instance.items[i], 0, i + 1);  // take a_{i+1}
    r.machine.add_transition(i, 0, 0, i + 1);                  // skip it
  }
  r.source = automata::Configuration{0, 0, 0};
  r.target = automata::Configuration{p, instance.target, 0};
  return r;
}

std::optional<std::vector<bool>> decode_subset(const SubsetSumInstance& instance, const automata::Witness& witness) {
  const size_t p = instance.items.size();
  if (!witness.cycles.empty() || witness.walk.size() != p) return std::nullopt;
  std::vector<bool> chosen(p);
  for (size_t i = 0; i < p; ++i) {
    if (witness.walk[i] == take_transition(i)) chosen[i] = true;
    else if (witness.walk[i] != skip_transition(i)) return std::nullopt;
  }
  return chosen;
}

BigInt subset_total(const SubsetSumInstance& instance, const std::vector<bool>& chosen) {
  BigInt total = 0;
  for (size_t i = 0; i < instance.items.size() && i < chosen.size(); ++i)
    if (chosen[i]) total += instance.items[i];
  return total;
}

}  // namespace footlab::reductions
