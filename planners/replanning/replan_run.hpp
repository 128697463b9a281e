#pragma once
// `footlab replan` as one call, shared by the CLI and the Python module: the scenario run by the
// executor and the replanner (loop.hpp) on the direct lower-leg test of the default transition
// model, and RUN.json with the independent audit of the executed samples against the boxes as
// they were then (collision_audit.hpp).
#include <vector>

#include "planners/replanning/collision_audit.hpp"
#include "planners/replanning/loop.hpp"

namespace footlab::planners::replanning {

struct ReplanRun {
  Run run;
  std::vector<AuditHit> hits;
  support::Json doc;  // RUN.json
};

ReplanRun replan(const robot::Robot& robot, const Scenario& scenario, const RunOptions& options, int jobs);

}  // namespace footlab::planners::replanning
