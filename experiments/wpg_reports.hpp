#pragma once
// The documents of `footlab wpg step` and `footlab wpg sequence`, shared by the CLI and the
// Python module (python/wpg.cpp): f_sigma of one transition with its four terms (eq. 3.3), and
// a walk of transitions sampled at the gait's sample_dt, raw or smoothed (§4.2.2).
#include <string>
#include <vector>

#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::experiments {

namespace wpg = planners::wpg;

// f_sigma of <Q_support, (x, y, theta), Q_other> and the --json document of `footlab wpg step`.
struct StepReport {
  wpg::Feasibility feasibility;
  support::Json doc;
};
StepReport step_report(const planners::robot::Robot& robot, planners::robot::Side support, double x, double y,
                          double theta_deg, const wpg::Margins& margins);

struct SequenceReport {
  wpg::Sequence sequence;
  std::vector<wpg::Sample> samples;
  bool reachable = true;  // IK found at every sample
  support::Json doc;      // TRAJ.json without its "csv" field
};
SequenceReport sequence_report(const planners::robot::Robot& robot, const wpg::StepsFile& steps, bool smooth,
                               bool thesis_form);

}  // namespace footlab::experiments
