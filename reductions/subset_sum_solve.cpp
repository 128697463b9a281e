#include "reductions/subset_sum_solve.hpp"

#include "support/error.hpp"

namespace footlab::reductions {

support::Json solve_subset_sum(const SubsetSumInstance& instance, const SubsetSumReduction& reduction,
                               const automata::ReachQuery& limited) {
  automata::ReachQuery q = limited;
  q.machine = &reduction.machine;
  q.source = reduction.source;
  q.target = reduction.target;
  const automata::ReachResult res = automata::reach(q);
  support::Json doc;
  doc["answer"] = automata::answer_text(res);
  doc["reachable"] = res.unknown ? support::Json(nullptr) : support::Json(res.reachable);
  if (res.unknown) doc["unknown_reason"] = res.unknown_reason;
  doc["resources"] = res.stats.resources;
  doc["seconds"] = res.stats.seconds;
  doc["subset"] = nullptr;
  if (res.witness) {
    const auto chosen = decode_subset(instance, *res.witness);
    ensure(chosen && subset_total(instance, *chosen) == instance.target,
           "reduce subset-sum: the witness does not decode to a solution");
    support::Json subset = support::Json::array();
    for (size_t i = 0; i < chosen->size(); ++i)
      if ((*chosen)[i]) subset.push_back(i + 1);
    doc["subset"] = subset;
  }
  return doc;
}

}  // namespace footlab::reductions
