#pragma once
// The documents of `footlab wpg step` and `footlab wpg sequence`, shared by the CLI and the
// Python module (python/wpg.cpp): f_sigma of one transition with its four terms (eq. 3.3), and
// a walk of STEPS.json's transitions sampled at the gait's sample_dt, by the half-steps of
// §4.2.1 (raw, or smoothed as in §4.2.2) or by the preview-control execution generator.
#include <string>
#include <vector>

#include "planners/preview/execution.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::experiments {

namespace wpg = planners::wpg;

// f_sigma of <Q_support, (x, y, theta), Q_other> and the --json document of `footlab wpg step`.
struct StepReport {
  wpg::Feasibility feasibility;
  support::Json doc;
};
// With `dynamic_filter`, f_sigma of the motion after the dynamic filter (wpg/dynamic_filter.hpp),
// and the filter's report in the document.
StepReport step_report(const planners::robot::Robot& robot, planners::robot::Side support, double x, double y,
                       double theta_deg, const wpg::Margins& margins, bool dynamic_filter = false);

// The flags of `footlab wpg sequence` that choose the motion.
struct SequenceOptions {
  std::string generator = "halfstep";  // halfstep or preview
  bool smooth = false, thesis_form = false;
  bool dynamic_filter = false;  // the half-steps' waist moved by wpg/dynamic_filter.hpp
  planners::preview::ExecutionParameters preview;
};
// InputError naming the CLI's flag when the options do not go together.
void check_sequence_options(const SequenceOptions& options);

struct SequenceReport {
  std::vector<wpg::Sample> samples;
  support::Json doc;      // TRAJ.json without its "csv" field, with the motion's "checks"
  double duration_s = 0;
  std::size_t pieces = 0;  // half-steps (halfstep) or steps (preview)
  bool checks_pass = false;
  bool reachable = true;   // IK found at every sample
};
SequenceReport sequence_report(const planners::robot::Robot& robot, const wpg::StepsFile& steps,
                               const SequenceOptions& options);

}  // namespace footlab::experiments
