#include "experiments/wpg_reports.hpp"

#include <numbers>

#include "planners/preview/trajectory_io.hpp"
#include "planners/wpg/dynamic_filter.hpp"
#include "planners/wpg/motion_report.hpp"
#include "planners/wpg/smoothing.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

using planners::robot::Side;
namespace preview = planners::preview;

StepReport step_report(const planners::robot::Robot& r, Side support, double x, double y, double theta_deg,
                       const wpg::Margins& margins, bool dynamic_filter) {
  const wpg::Placement step{x, y, theta_deg * std::numbers::pi / 180};
  const wpg::Sequence seq = wpg::make_walk(r, support, {step});
  const planners::robot::SelfCollision collision(r);
  std::vector<wpg::Sample> samples = wpg::sample(r, seq, r.gait.sample_dt);
  support::Json filter_doc;
  if (dynamic_filter) {
    wpg::DynamicFilterOptions options;
    options.margins = margins;
    filter_doc = wpg::filter_waist(r, collision, samples, options).to_json();
  }
  const wpg::Feasibility f = wpg::evaluate_feasibility(r, collision, samples, margins);
  support::Json doc = f.to_json();
  if (dynamic_filter) doc["dynamic_filter"] = filter_doc;
  doc["step"] = {{"x", x}, {"y", y}, {"theta_deg", theta_deg}, {"support", support == Side::left ? "left" : "right"}};
  doc["margins"] = {{"sigma_sc_m", margins.sc}, {"sigma_jl_rad", margins.jl},
                    {"sigma_zd_m", margins.zd}, {"sigma_vz_m2", margins.vz}};
  doc["feasible"] = f.f_sigma > 0;
  doc["robot"] = r.to_json();
  return {f, doc};
}

void check_sequence_options(const SequenceOptions& o) {
  const bool preview = o.generator == "preview";
  if (!preview && o.generator != "halfstep")
    throw InputError("--generator", "expected halfstep or preview, got '" + o.generator + "'");
  if (preview && (o.smooth || o.thesis_form || o.dynamic_filter))
    throw InputError("--generator",
                     "preview takes none of --smooth, --thesis-form, --dynamic-filter (they are the half-steps')");
  const preview::ExecutionTiming& T = o.preview.timing;
  if (!(T.single_support >= 2 * T.rise && T.single_support <= 5))
    throw InputError("--single-support", "must lie in [" + std::to_string(2 * T.rise) + ", 5] s");
  if (!(T.double_support > 0 && T.double_support <= 5)) throw InputError("--double-support", "must lie in (0, 5] s");
}

SequenceReport sequence_report(const planners::robot::Robot& r, const wpg::StepsFile& steps, const SequenceOptions& o) {
  check_sequence_options(o);
  const planners::robot::SelfCollision collision(r);
  SequenceReport out;
  if (o.generator == "preview") {
    const preview::ExecutionGenerator generator(r, o.preview);
    preview::Execution walk = generator.generate(steps);
    out.doc = preview::execution_json(r, generator, steps, walk);
    out.samples = std::move(walk.samples);
    out.duration_s = out.doc["duration_s"].get<double>();
    out.pieces = steps.steps.size();
  } else {
    const wpg::BoundarySolve form = o.thesis_form ? wpg::BoundarySolve::closed_form : wpg::BoundarySolve::at_rest;
    wpg::Sequence seq = wpg::make_walk(r, steps.first_support, steps.steps, form, steps.swing_heights);
    if (o.smooth) wpg::smooth(r, seq, wpg::kinematic_check(r, collision));
    out.samples = wpg::sample(r, seq, r.gait.sample_dt);
    support::Json filter_doc;
    if (o.dynamic_filter) filter_doc = wpg::filter_waist(r, collision, out.samples).to_json();
    bool reachable = true;
    for (const auto& s : out.samples) reachable = reachable && s.reachable;
    out.doc = wpg::trajectory_json(r, steps, seq, o.smooth, out.samples.size(), reachable);
    if (o.dynamic_filter) out.doc["dynamic_filter"] = filter_doc;
    out.doc["generator"] = "halfstep";
    out.doc["com_boundary"] = o.thesis_form ? "thesis" : "at_rest";
    out.doc["seconds_per_step"] = seq.duration() / static_cast<double>(steps.steps.size());
    out.duration_s = seq.duration();
    out.pieces = seq.size();
  }
  for (const auto& s : out.samples) out.reachable = out.reachable && s.reachable;
  const wpg::MotionReport checks = wpg::check_motion(r, collision, out.samples, steps.first_support, steps.steps);
  out.doc["checks"] = checks.to_json(r);
  out.checks_pass = checks.passes(r);
  return out;
}

}  // namespace footlab::experiments
