#include "planners/replanning/replan_run.hpp"

#include "planners/discrete/swept_volume.hpp"
#include "planners/replanning/run_files.hpp"

namespace footlab::planners::replanning {

ReplanRun replan(const robot::Robot& robot, const Scenario& scenario, const RunOptions& options, int jobs) {
  const discrete::TransitionModel model(discrete::default_transition_model(robot, jobs), robot.gait.via_z);
  const discrete::SimpleSetup base(robot, scenario.scene, model, discrete::LowerLegModel::direct(robot, model, jobs),
                                   scenario.settings.point_spacing, jobs);
  ReplanRun out;
  out.run = run_scenario(scenario, base, options);
  out.doc = run_json(out.run, scenario, options);
  out.hits = audit_collisions(robot, scenario, out.run);
  support::Json audit = support::Json::array();
  for (const auto& h : out.hits) audit.push_back({{"t", h.t}, {"link", robot::link_name(h.link)}, {"box", h.box}});
  out.doc["audit_collisions"] = audit;
  return out;
}

}  // namespace footlab::planners::replanning
