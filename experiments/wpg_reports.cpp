#include "experiments/wpg_reports.hpp"

#include <numbers>

#include "planners/wpg/smoothing.hpp"
#include "support/error.hpp"

namespace footlab::experiments {

using planners::robot::Side;

StepReport step_report(const planners::robot::Robot& r, Side support, double x, double y, double theta_deg,
                          const wpg::Margins& margins) {
  const wpg::Placement step{x, y, theta_deg * std::numbers::pi / 180};
  const wpg::Sequence seq = wpg::make_walk(r, support, {step});
  const planners::robot::SelfCollision collision(r);
  const wpg::Feasibility f = wpg::evaluate_feasibility(r, collision, wpg::sample(r, seq, r.gait.sample_dt), margins);
  support::Json doc = f.to_json();
  doc["step"] = {{"x", x}, {"y", y}, {"theta_deg", theta_deg}, {"support", support == Side::left ? "left" : "right"}};
  doc["margins"] = {{"sigma_sc_m", margins.sc}, {"sigma_jl_rad", margins.jl},
                    {"sigma_zd_m", margins.zd}, {"sigma_vz_m2", margins.vz}};
  doc["feasible"] = f.f_sigma > 0;
  doc["robot"] = r.to_json();
  return {f, doc};
}

SequenceReport sequence_report(const planners::robot::Robot& r, const wpg::StepsFile& steps, bool smooth,
                               bool thesis_form) {
  SequenceReport out;
  const wpg::BoundarySolve form = thesis_form ? wpg::BoundarySolve::closed_form : wpg::BoundarySolve::at_rest;
  out.sequence = wpg::make_walk(r, steps.first_support, steps.steps, form);
  const planners::robot::SelfCollision collision(r);
  if (smooth) wpg::smooth(r, out.sequence, wpg::kinematic_check(r, collision));
  out.samples = wpg::sample(r, out.sequence, r.gait.sample_dt);
  for (const auto& s : out.samples) out.reachable = out.reachable && s.reachable;
  out.doc = wpg::trajectory_json(r, steps, out.sequence, smooth, out.samples.size(), out.reachable);
  out.doc["com_boundary"] = thesis_form ? "thesis" : "at_rest";
  return out;
}

}  // namespace footlab::experiments
