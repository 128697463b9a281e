#pragma once
// What the claim ch5-replanning keeps of a run (the outcome and the event records, not the
// motion), as JSON and back with every number exactly as computed: the form in which the runs
// travel between the ranks of `footlab reproduce` under mpirun (support::map_items).
#include <cstddef>
#include <vector>

#include "planners/replanning/loop.hpp"
#include "support/json.hpp"

namespace footlab::planners::replanning {

struct RunSummary {
  bool planned = false, reached_goal = false;
  std::size_t steps = 0;    // of the executed motion
  double duration_s = 0;
  std::vector<EventRecord> events;
  std::size_t collisions = 0;  // executed samples meeting a box (the audit, collision_audit.hpp)
};
RunSummary summarize(const Run& run, std::size_t collisions);

void to_json(support::Json& json, const RunSummary& summary);
void from_json(const support::Json& json, RunSummary& summary);

}  // namespace footlab::planners::replanning
