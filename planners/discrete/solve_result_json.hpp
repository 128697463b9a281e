#pragma once
// A solve result as JSON and back, every number exactly as computed: the form in which trials
// travel between the ranks of `footlab reproduce` under mpirun (support::map_items). The plan
// itself travels as PLAN.json's object (planners/scene/plan.hpp), checked again when read.
#include "planners/discrete/simple_setup.hpp"
#include "support/json.hpp"

namespace footlab::planners::discrete {

void to_json(support::Json& json, const SolveResult& result);
void from_json(const support::Json& json, SolveResult& result);

}  // namespace footlab::planners::discrete
