#include "planners/discrete/planner.hpp"

#include <cmath>

#include "support/cpu_time.hpp"
#include "support/error.hpp"

namespace footlab::planners::discrete {

const char* to_string(Status status) {
  switch (status) {
    case Status::exact_solution: return "exact solution";
    case Status::timeout: return "timeout";
    case Status::invalid_start: return "invalid start";
    case Status::invalid_goal: return "invalid goal";
    case Status::infeasible: return "infeasible";
  }
  return "?";
}

void Planner::setup(const ProblemDefinition& problem) {
  ensure(problem.scene && problem.robot && problem.checker, "Planner::setup: incomplete problem definition");
  problem_ = problem;
  set_up_ = true;
  reset();
}

double Planner::elapsed() const {
  if (cpu_clock_) return support::thread_cpu_seconds() - start_cpu_;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Planner::record_solution(std::size_t steps) {
  if (steps_first_) return;
  steps_first_ = steps;
  time_first_ = elapsed();
  checks_first_ = problem_.checker->counts().checks - checks_before_;
}

Status Planner::solve(const Termination& termination) {
  ensure(set_up_, "Planner::solve before setup");
  start_ = std::chrono::steady_clock::now();
  start_cpu_ = support::thread_cpu_seconds();
  cpu_clock_ = termination.thread_cpu_clock;
  iterations_ = 0;
  steps_first_.reset();
  time_first_.reset();
  checks_first_.reset();
  const scene::Scene& scene = *problem_.scene;
  const CheckCounts counts_before = problem_.checker->counts();
  checks_before_ = counts_before.checks;
  plan_ = scene::Plan{};
  plan_.planner = name();
  plan_.first_support = scene.start.foot;
  plan_.footprints = {scene.start};
  status_ = Status::timeout;
  if (!scene::sole_free(scene, *problem_.robot, scene.start)) {
    status_ = Status::invalid_start;
  } else if (!(scene.goal.radius > 0) || !scene.bounds.contains(scene.goal.x, scene.goal.y)) {
    status_ = Status::invalid_goal;
  } else {
    bool finished = false;
    while (true) {
      if (termination.stop && termination.stop->load(std::memory_order_relaxed)) break;
      if (termination.max_iterations && iterations_ >= *termination.max_iterations) break;
      if (termination.time_limit_s && elapsed() >= *termination.time_limit_s) break;
      ++iterations_;
      if (!step()) {
        finished = true;
        break;
      }
    }
    const auto transitions = solution();
    if (transitions) {
      plan_ = make_plan(problem_, *transitions);
      plan_.planner = name();
      plan_.steps_first = steps_first_ ? *steps_first_ : transitions->size();
      plan_.time_first_s = time_first_ ? *time_first_ : elapsed();
      plan_.checks_first = checks_first_ ? *checks_first_ : problem_.checker->counts().checks - checks_before_;
      status_ = Status::exact_solution;
    } else {
      status_ = finished ? finished_status_ : Status::timeout;
    }
  }
  plan_.seed = seed_;
  plan_.time_s = elapsed();
  const CheckCounts& counts = problem_.checker->counts();
  plan_.collision_checks = counts.checks - counts_before.checks;
  plan_.exact_checks = counts.exact_checks - counts_before.exact_checks;
  plan_.exact_rejections = counts.exact_rejections - counts_before.exact_rejections;
  plan_.tree_nodes = stored_states();
  return status_;
}

std::size_t step_bound(const scene::Scene& scene, const TransitionModel& model, double path_factor) {
  const double d = std::hypot(scene.start.x - scene.goal.x, scene.start.y - scene.goal.y) - scene.goal.radius;
  return static_cast<std::size_t>(std::ceil(path_factor * std::max(1.0, d / model.reach())));
}

std::optional<std::size_t> first_invalid_step(const ProblemDefinition& problem, const std::vector<std::size_t>& transitions) {
  scene::Footprint at = problem.scene->start;
  for (std::size_t k = 0; k < transitions.size(); ++k) {
    if (!problem.checker->verified(at, transitions[k])) return k;
    at = problem.model().landing(at, transitions[k]);
  }
  return std::nullopt;
}

scene::Plan make_plan(const ProblemDefinition& problem, const std::vector<std::size_t>& transitions) {
  scene::Plan plan;
  plan.found = true;
  plan.first_support = problem.scene->start.foot;
  plan.footprints = {problem.scene->start};
  for (std::size_t t : transitions) {
    const scene::Footprint& support = plan.footprints.back();
    plan.steps.push_back(problem.model().step(t, support.foot));
    plan.footprints.push_back(scene::successor(support, plan.steps.back()));
  }
  const TransitionModel& model = problem.model();
  plan.final_swing_height = transitions.empty() ? model.start_height : model.height_after(transitions.back());
  plan.cost = static_cast<double>(transitions.size());  // a fixed cost of 1 per transition (§5.3.1)
  return plan;
}

}  // namespace footlab::planners::discrete
