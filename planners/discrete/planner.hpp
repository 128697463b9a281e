#pragma once
// One interface for the discrete footstep planners, in the shape of OMPL's: a problem
// definition (scene, robot, transition model, collision checker), a planner with setup() and
// solve(termination condition), and a status saying which of exact solution, timeout, invalid
// start or invalid goal happened (plus OMPL's "infeasible" when a complete search ran out of
// states). RRT, A* and ARA* are interchangeable behind it, so one loop benchmarks them all.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "planners/discrete/transition_checker.hpp"
#include "planners/scene/plan.hpp"

namespace footlab::planners::discrete {

// The scene and the robot; the transition model is the checker's.
struct ProblemDefinition {
  const scene::Scene* scene = nullptr;
  const robot::Robot* robot = nullptr;
  TransitionChecker* checker = nullptr;  // counts its checks
  const TransitionModel& model() const { return checker->model(); }
};

// When solve() must return: a time limit, an iteration limit, or a flag set from another thread
// (anytime planners and the replanner can be interrupted); whichever comes first.
struct Termination {
  std::optional<double> time_limit_s;
  std::optional<std::uint64_t> max_iterations;
  const std::atomic<bool>* stop = nullptr;
  // The clock of time_limit_s and of the plan's time_s: wall-clock time (the default), or the
  // solving thread's CPU time, which the machine's load and the number of runs side by side do
  // not change (the claims' budgets).
  bool thread_cpu_clock = false;
};

enum class Status { exact_solution, timeout, invalid_start, invalid_goal, infeasible };
const char* to_string(Status status);

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  // Checks the problem (the start sole must be free; the goal inside the bounds) and resets the
  // planner's data structures.
  void setup(const ProblemDefinition& problem);
  Status solve(const Termination& termination);
  // The answer of the last solve(): found or not, the steps and footprints, the statistics.
  const scene::Plan& plan() const { return plan_; }
  Status status() const { return status_; }
  std::uint64_t iterations() const { return iterations_; }

 protected:
  // One unit of work (an RRT extension, an A* expansion); returns false when the planner is
  // done (a solution it accepts, or nothing left to search: set finished_status_).
  virtual void reset() = 0;
  virtual bool step() = 0;
  // The best solution so far (empty: none), as the sequence of transition indices from the start.
  virtual std::optional<std::vector<std::size_t>> solution() const = 0;
  virtual std::uint64_t stored_states() const = 0;
  // Seconds since solve() started, on the termination's clock.
  double elapsed() const;
  // A planner calls this when it has a new best plan of `steps` steps (verified): the first one's
  // steps, time and collision checks go into the plan (steps_first, time_first_s, checks_first).
  void record_solution(std::size_t steps);

  const ProblemDefinition& problem() const { return problem_; }
  Status finished_status_ = Status::infeasible;
  std::uint64_t seed_ = 0;  // recorded in the plan

 private:
  ProblemDefinition problem_;
  scene::Plan plan_;
  Status status_ = Status::timeout;
  std::uint64_t iterations_ = 0;
  std::optional<std::size_t> steps_first_;
  std::optional<double> time_first_;
  std::optional<std::uint64_t> checks_first_;
  std::uint64_t checks_before_ = 0;  // the checker's count when solve() started
  std::chrono::steady_clock::time_point start_;
  double start_cpu_ = 0;
  bool cpu_clock_ = false;
  bool set_up_ = false;
};

// The stop rule's bound on the number of steps (rrt.hpp): ceil(path_factor * max(1, (|start -
// goal| - radius) / reach)), reach being the largest |(x, y)| of a transition.
std::size_t step_bound(const scene::Scene& scene, const TransitionModel& model, double path_factor);

// The exact check of every step of a candidate plan from the scene's start, in order (the
// checker's verified()): the index of the first step that fails, none if all pass.
std::optional<std::size_t> first_invalid_step(const ProblemDefinition& problem, const std::vector<std::size_t>& transitions);

// The plan of a sequence of transitions from the scene's start.
scene::Plan make_plan(const ProblemDefinition& problem, const std::vector<std::size_t>& transitions);

}  // namespace footlab::planners::discrete
