#include "planners/feasibility/steer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <optional>

#include "planners/feasibility/parameter_space.hpp"
#include "support/cpu_time.hpp"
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

Mechanism parse_mechanism(const std::string& text, const std::string& where) {
  if (text == "thesis") return Mechanism::thesis;
  if (text == "verified") return Mechanism::verified;
  throw InputError(where, "unknown mechanism \"" + text + "\": expected thesis or verified");
}

const char* mechanism_name(Mechanism m) { return m == Mechanism::thesis ? "thesis" : "verified"; }

Placement next_swing(const Placement& to) {
  const Placement back = wpg::relative(to, {0, 0, 0});
  return {back.x, -back.y, -back.yaw};
}

namespace {

bool in_box(double x, double y) { return x >= kXMin && x <= kXMax && y >= kYMin && y <= kYMax; }

}  // namespace

Request into_domain(const Request& q) {
  Request r{std::clamp(q.x, kXMin, kXMax), std::clamp(q.y, kYMin, kYMax), q.yaw};
  auto leaves_in_box = [&](double yaw) {
    const Placement s = next_swing({r.x, r.y, yaw});
    return in_box(s.x, s.y);
  };
  if (leaves_in_box(r.yaw)) return r;
  double lo = 0, hi = 1;  // fractions of the requested turn: lo's next swing foot lies in the box, hi's does not
  for (int i = 0; i < 40; ++i) {
    const double mid = (lo + hi) / 2;
    (leaves_in_box(mid * q.yaw) ? lo : hi) = mid;
  }
  r.yaw = lo * q.yaw;
  return r;
}

namespace {

// The posture between two boundaries, in the thesis's frame (left swing foot): the swing foot
// relative to the support foot, and which foot swings.
struct Posture {
  Placement swing;
  bool left_swing = true;

  ExecutedStep step_to(const Request& q, std::size_t index, double value) const {
    ExecutedStep e;
    e.request_index = index;
    e.step = {swing, {q.x, q.y, q.yaw}};
    e.request = {q.x, left_swing ? q.y : -q.y, left_swing ? q.yaw : -q.yaw};
    e.left_swing = left_swing;
    e.approximation = value;
    return e;
  }
  // After the step: the old support foot becomes the swing foot.
  void advance(const ExecutedStep& e) {
    swing = next_swing(e.step.to);
    left_swing = !left_swing;
  }
};

double wall_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

bool same_landing(const Placement& a, const Placement& b) { return a.x == b.x && a.y == b.y && a.yaw == b.yaw; }

// The verified mechanism at one boundary: the requests of the period judged feasible, verified
// by f_sigma from the last one back, within `budget` evaluations (a request landing exactly
// where a rejected one does has the same step, since the posture is that of the whole period,
// and is skipped without an evaluation). Returns the index in `judged` of the one to execute.
std::optional<std::size_t> verify(std::vector<ExecutedStep>& judged, const StepEvaluator& evaluator, std::size_t budget,
                                  VerificationStats& stats) {
  const double cpu0 = support::thread_cpu_seconds(), wall0 = wall_seconds();
  std::optional<std::size_t> chosen;
  std::vector<Placement> rejected;
  std::size_t evaluations = 0;
  bool exhausted = false;
  for (std::size_t k = judged.size(); k-- > 0;) {
    const Placement& to = judged[k].step.to;
    if (std::any_of(rejected.begin(), rejected.end(), [&](const Placement& r) { return same_landing(r, to); })) continue;
    if (evaluations == budget) {
      exhausted = true;
      break;
    }
    judged[k].truth = evaluator.evaluate(judged[k].step);
    ++evaluations;
    if (judged[k].truth.f_sigma > 0) {
      chosen = k;
      break;
    }
    rejected.push_back(to);
  }
  ++stats.boundaries_with_candidate;
  stats.rejected_requests += rejected.size();
  const bool candidate_passed = chosen && *chosen == judged.size() - 1;
  stats.vetoed_candidates += !candidate_passed;
  stats.fallbacks_used += chosen && !candidate_passed;
  stats.all_rejected += !chosen;
  stats.budget_exhausted += exhausted;
  stats.add_boundary(evaluations, support::thread_cpu_seconds() - cpu0, wall_seconds() - wall0);
  if (chosen) judged[*chosen].fallback = judged.size() - 1 - *chosen;
  return chosen;
}

}  // namespace

void VerificationStats::add_boundary(std::size_t n, double cpu, double wall) {
  evaluations += n;
  max_evaluations = std::max(max_evaluations, n);
  cpu_seconds += cpu;
  max_cpu_seconds = std::max(max_cpu_seconds, cpu);
  max_wall_seconds = std::max(max_wall_seconds, wall);
}

support::Json VerificationStats::to_json(double step_period) const {
  const double boundaries = static_cast<double>(std::max<std::size_t>(boundaries_with_candidate, 1));
  return {{"budget_f_sigma_per_boundary", budget},
          {"boundaries_with_candidate", boundaries_with_candidate},
          {"vetoed_candidates", vetoed_candidates},
          {"fallbacks_used", fallbacks_used},
          {"all_rejected", all_rejected},
          {"budget_exhausted", budget_exhausted},
          {"rejected_requests", rejected_requests},
          {"f_sigma_evaluations", {{"total", evaluations},
                                   {"max_per_boundary", max_evaluations},
                                   {"mean_per_boundary_with_candidate", static_cast<double>(evaluations) / boundaries}}},
          {"time_per_boundary", {{"max_cpu_ms", 1e3 * max_cpu_seconds},
                                 {"mean_cpu_ms", 1e3 * cpu_seconds / boundaries},
                                 {"max_wall_ms", 1e3 * max_wall_seconds},
                                 {"max_cpu_share_of_step_period", max_cpu_seconds / step_period},
                                 {"max_wall_share_of_step_period", max_wall_seconds / step_period}}}};
}

SteerResult steer(const approx::CompiledApproximation& f, const StepEvaluator& evaluator, const Stream& stream,
                  const SteerOptions& options) {
  ensure(f.dimension() == 4, "steer: expects the 4-parameter approximation");
  ensure(options.budget >= 1 && options.budget <= kMaxBudget, "steer: budget out of range");
  const approx::Box box = parameter_box();
  SteerResult r;
  r.mechanism = options.mechanism;
  r.step_period = stream.step_period;
  r.verification.budget = options.budget;
  // The start of `wpg preview` (preview::plan_from_steps): the left foot at the via-point's offset.
  Posture posture{{0, evaluator.robot().gait.via_y, 0}};
  std::vector<ExecutedStep> judged;  // the requests of the current period judged feasible, in order
  const std::size_t per_step = static_cast<std::size_t>(std::lround(stream.step_period / stream.period));
  for (std::size_t i = 0; i < stream.requests.size(); ++i) {
    const Request& asked = stream.requests[i];
    const Request q = into_domain(asked);
    ++r.requests;
    r.turned_into_domain += q.x != asked.x || q.y != asked.y || q.yaw != asked.yaw;
    // Every 20 ms: the request is judged from the current posture (Fig. 3.9).
    const double x[4] = {posture.swing.x, posture.swing.y, q.x, q.y};
    if (!box.contains(x)) {
      ++r.out_of_domain;
    } else if (const double v = f.evaluate(x); v > 0) {
      ++r.judged_feasible;
      judged.push_back(posture.step_to(q, i, v));
    }
    if ((i + 1) % per_step != 0) continue;
    // A step boundary: execute the chosen request, or stand.
    std::optional<std::size_t> chosen;
    if (!judged.empty())
      chosen = options.mechanism == Mechanism::thesis ? std::optional<std::size_t>(judged.size() - 1)
                                                      : verify(judged, evaluator, options.budget, r.verification);
    r.idle_no_candidate += judged.empty();
    if (chosen) {
      ExecutedStep& e = judged[*chosen];
      e.t = static_cast<double>(i + 1) * stream.period;
      r.steps.push_back(e);
      posture.advance(e);
    } else {
      ++r.idle_periods;
    }
    judged.clear();
  }
  // The thesis's mechanism never evaluates f_sigma: its steps are checked afterwards.
  if (options.mechanism == Mechanism::thesis)
    support::parallel_for(r.steps.size(), options.jobs,
                          [&](std::size_t k) { r.steps[k].truth = evaluator.evaluate(r.steps[k].step); });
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
                    {"request_index", s.request_index},
                    {"fallback", s.fallback},
                    {"swing", s.left_swing ? "left" : "right"},
                    {"from", {s.step.from.x, s.step.from.y, s.step.from.yaw / kDeg}},
                    {"to", {s.step.to.x, s.step.to.y, s.step.to.yaw / kDeg}},
                    {"approximation", s.approximation},
                    {"f_sigma", std::isfinite(s.truth.f_sigma) ? support::Json(s.truth.f_sigma) : support::Json(nullptr)}});
  support::Json doc = {{"mechanism", mechanism_name(mechanism)},
                       {"requests", requests},
                       {"judged_feasible", judged_feasible},
                       {"turned_into_domain", turned_into_domain},
                       {"out_of_domain", out_of_domain},
                       {"idle_step_periods", idle_periods},
                       {"idle_no_candidate", idle_no_candidate},
                       {"steps_executed", steps.size()},
                       {"executed_infeasible_by_f_sigma", infeasible_executed()},
                       {"steps", list}};
  if (mechanism == Mechanism::verified) doc["verification"] = verification.to_json(step_period);
  return doc;
}

}  // namespace footlab::planners::feasibility
