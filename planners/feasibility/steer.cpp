#include "planners/feasibility/steer.hpp"

#include <cmath>
#include <numbers>

#include "planners/feasibility/parameter_space.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"
#include "support/rng.hpp"

namespace footlab::planners::feasibility {

namespace {
constexpr double kDeg = std::numbers::pi / 180;
}

Stream read_stream(const std::string& path) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, path);
  root.expect_keys({"period_s", "step_period_s", "requests"});
  Stream s;
  s.period = root["period_s"].as_double();
  if (!(s.period > 0 && s.period <= 1)) root["period_s"].fail("must lie in (0, 1] s");
  s.step_period = root["step_period_s"].as_double();
  if (!(s.step_period >= s.period && s.step_period <= 10)) root["step_period_s"].fail("must lie in [period_s, 10] s");
  const support::JsonField list = root["requests"];
  const std::size_t n = list.expect_array(1);
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField r = list[i];
    if (r.expect_array(3) != 3) r.fail("expected [x, y, theta_deg]");
    const double theta = r[2].as_double();
    if (!(std::abs(theta) < 90)) r[2].fail("theta_deg must lie in (-90, 90)");
    s.requests.push_back({r[0].as_double(), r[1].as_double(), theta * kDeg});
  }
  return s;
}

Stream scripted_stream(double seconds, std::uint64_t seed) {
  Stream s;
  support::Rng rng(seed);
  const std::size_t n = static_cast<std::size_t>(seconds / s.period);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * s.period;
    // Incommensurate slow sweeps of the two axes and of the turn, plus a small tremor.
    const double x = 0.22 * std::sin(2 * std::numbers::pi * t / 23.0) + 0.01 * rng.normal();
    const double y = 0.225 + 0.06 * std::sin(2 * std::numbers::pi * t / 9.7) + 0.005 * rng.normal();
    const double yaw = 5 * kDeg * std::sin(2 * std::numbers::pi * t / 13.1);
    s.requests.push_back({x, y, yaw});
  }
  return s;
}

support::Json stream_json(const Stream& s) {
  support::Json list = support::Json::array();
  for (const Request& r : s.requests) list.push_back({r.x, r.y, r.yaw / kDeg});
  return {{"period_s", s.period}, {"step_period_s", s.step_period}, {"requests", list}};
}

SteerResult steer(const approx::CompiledApproximation& f, const StepEvaluator& evaluator, const Stream& stream,
                  int jobs) {
  ensure(f.dimension() == 4, "steer: expects the 4-parameter approximation");
  const approx::Box box = parameter_box();
  SteerResult r;
  // The posture, in the thesis's frame (left swing foot): the swing foot relative to the support.
  Placement swing{0, 0.19, 0};
  bool left_swing = true;
  std::optional<ExecutedStep> candidate;
  const std::size_t per_step = static_cast<std::size_t>(std::lround(stream.step_period / stream.period));
  for (std::size_t i = 0; i < stream.requests.size(); ++i) {
    const Request& q = stream.requests[i];
    ++r.requests;
    // Every 20 ms: the request is judged from the current posture (Fig. 3.9).
    const double x[4] = {swing.x, swing.y, q.x, q.y};
    if (!box.contains(x)) {
      ++r.out_of_domain;
    } else if (const double v = f.evaluate(x); v > 0) {
      ++r.judged_feasible;
      ExecutedStep e;
      e.step = {swing, {q.x, q.y, q.yaw}};
      e.request = {q.x, left_swing ? q.y : -q.y, left_swing ? q.yaw : -q.yaw};
      e.left_swing = left_swing;
      e.approximation = v;
      candidate = e;  // overwrites the previous candidate
    }
    if ((i + 1) % per_step != 0) continue;
    // A step boundary: execute the last feasible request, or stand.
    if (!candidate) {
      ++r.idle_periods;
      continue;
    }
    candidate->t = static_cast<double>(i + 1) * stream.period;
    r.steps.push_back(*candidate);
    // The old support foot becomes the swing foot, seen from the landed foot, mirrored to the
    // thesis's frame since the sides swap.
    const Placement back = wpg::relative(candidate->step.to, {0, 0, 0});
    swing = {back.x, -back.y, -back.yaw};
    left_swing = !left_swing;
    candidate.reset();
  }
  support::parallel_for(r.steps.size(), jobs, [&](std::size_t k) { r.steps[k].truth = evaluator.evaluate(r.steps[k].step); });
  return r;
}

std::size_t SteerResult::infeasible_executed() const {
  std::size_t n = 0;
  for (const ExecutedStep& s : steps) n += !(s.truth.f_sigma > 0);
  return n;
}

support::Json SteerResult::to_json() const {
  support::Json list = support::Json::array();
  for (const ExecutedStep& s : steps)
    list.push_back({{"t", s.t},
                    {"swing", s.left_swing ? "left" : "right"},
                    {"from", {s.step.from.x, s.step.from.y, s.step.from.yaw / kDeg}},
                    {"to", {s.step.to.x, s.step.to.y, s.step.to.yaw / kDeg}},
                    {"approximation", s.approximation},
                    {"f_sigma", std::isfinite(s.truth.f_sigma) ? support::Json(s.truth.f_sigma) : support::Json(nullptr)}});
  return {{"requests", requests},
          {"judged_feasible", judged_feasible},
          {"out_of_domain", out_of_domain},
          {"idle_step_periods", idle_periods},
          {"steps_executed", steps.size()},
          {"executed_infeasible_by_f_sigma", infeasible_executed()},
          {"steps", list}};
}

}  // namespace footlab::planners::feasibility
