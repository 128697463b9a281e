#pragma once
// The gamepad experiment of §3.5.3, simulated: a stream of requested steps every `period`
// seconds (the objective footprint relative to the support foot and an orientation change),
// each judged by the approximation from the current posture. At each step boundary one of two
// mechanisms picks the step to execute:
//  - thesis (Fig. 3.9): the last request judged feasible since the previous boundary, or stand
//    when there is none; the approximation is the only filter, so its false positives and the
//    orientations the 4-parameter space drops (§3.4.2) are executed too;
//  - verified (footlab's): that candidate is verified by the true f_sigma of its isolated step,
//    orientations included (§3.4.1); if it fails, the earlier requests of the period judged
//    feasible are verified, most recent first, within a budget of f_sigma evaluations per
//    boundary; the first that passes is executed, else the robot stands.
// The executed steps form a walk for the preview-control generator (executed_walk.hpp).
#include <vector>

#include "planners/approx/compiled.hpp"
#include "planners/feasibility/isolated_step.hpp"

namespace footlab::planners::feasibility {

// A request in the frame of the support foot, written for a left swing foot (the thesis's
// frame, Fig. 3.5); for a right swing foot it is mirrored (y -> -y, yaw -> -yaw).
struct Request {
  double x = 0, y = 0.19, yaw = 0;  // m, m, rad
};

struct Stream {
  double period = 0.02;       // s between requests (20 ms, §3.5.3)
  double step_period = 0.8;   // s between step boundaries (the generator's single + double support)
  std::vector<Request> requests;
};
Stream read_stream(const std::string& path);  // STREAM.json; InputError naming the field
// The swing foot of the next step after landing at `to`: the old support foot, seen from the
// landed foot, mirrored to a left swing foot since the sides swap.
Placement next_swing(const Placement& to);
// The request turned into the domain of the approximation (the box of §3.4.2): its landing
// clamped into the box, as a gamepad's axes saturate, and its turn reduced towards 0 (by
// bisection) until the foot it leaves behind, next_swing, lies in the box too, so that the next
// requests can be judged; a turn of 0 always does, the box being symmetric in x. Unchanged when
// the request is inside.
Request into_domain(const Request& q);

// A scripted user: the two axes swept slowly (forward within +-0.22 m, lateral 0.165 to 0.285 m,
// turning within +-5 degrees), with jitter, from `seed`: `seconds` of requests.
Stream scripted_stream(double seconds, std::uint64_t seed);
support::Json stream_json(const Stream& stream);

enum class Mechanism { thesis, verified };
Mechanism parse_mechanism(const std::string& text, const std::string& where);  // InputError naming `where`
const char* mechanism_name(Mechanism mechanism);

struct SteerOptions {
  Mechanism mechanism = Mechanism::verified;
  // f_sigma evaluations per boundary (verified): 8 x 1.1 ms CPU (bench_planners_feasibility)
  // is about 1 % of the 0.8 s step period.
  std::size_t budget = 8;
  int jobs = 1;  // threads for the thesis mechanism's after-the-fact f_sigma of its steps
};
inline constexpr std::size_t kMaxBudget = 1000;

struct ExecutedStep {
  double t = 0;               // the boundary at which it starts
  std::size_t request_index = 0;  // in the stream
  std::size_t fallback = 0;   // verified: how many requests judged feasible after it in its period (0: the candidate)
  StepGeometry step;          // in the stable foot's frame, mirrored to a left swing foot
  Placement request;          // as requested (STEPS form: in the support foot's frame, actual side)
  bool left_swing = true;
  double approximation = 0;   // its value when judged
  wpg::Feasibility truth;     // the true f_sigma of the isolated step (the mechanism's own record)
};

// The verified mechanism's boundaries. Times are the calling thread's CPU time (what the
// verification costs, whatever the machine's load) and wall time.
struct VerificationStats {
  std::size_t budget = 0;
  std::size_t boundaries_with_candidate = 0;
  std::size_t vetoed_candidates = 0;  // boundaries whose candidate failed f_sigma
  std::size_t fallbacks_used = 0;     // ... and an earlier request of the period passed
  std::size_t all_rejected = 0;       // ... and none passed within the budget: the robot stands
  std::size_t budget_exhausted = 0;   // boundaries that used the whole budget without a pass
  std::size_t rejected_requests = 0;  // f_sigma evaluations that failed
  std::size_t evaluations = 0, max_evaluations = 0;  // f_sigma evaluations, in all and at one boundary
  double cpu_seconds = 0, max_cpu_seconds = 0, max_wall_seconds = 0;
  void add_boundary(std::size_t evaluations, double cpu_seconds, double wall_seconds);
  support::Json to_json(double step_period) const;
};

struct SteerResult {
  Mechanism mechanism = Mechanism::verified;
  double step_period = 0.8;
  std::size_t requests = 0, judged_feasible = 0;
  std::size_t turned_into_domain = 0;  // requests changed by into_domain
  std::size_t out_of_domain = 0;       // judged from outside the box: 0 since into_domain
  std::size_t idle_periods = 0;       // all of them
  std::size_t idle_no_candidate = 0;  // no request of the period judged feasible
  VerificationStats verification;     // verified only
  std::vector<ExecutedStep> steps;
  std::size_t infeasible_executed() const;  // by the steps' own `truth`
  support::Json to_json() const;
};

SteerResult steer(const approx::CompiledApproximation& approximation, const StepEvaluator& evaluator,
                  const Stream& stream, const SteerOptions& options);

}  // namespace footlab::planners::feasibility
