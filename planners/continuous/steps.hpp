#pragma once
// Phase 2 (§6.7.2, Algorithm 4): the continuous path s(t), t ∈ [0, 1], turned into a sequence
// of footprints. From the double support (c_L, c_R) at t, SETNEXTLEFTSTEP (and its right twin)
// searches by dichotomy on t_new ∈ (t, min(1, t + Δ_max)] the largest t_new (to ε) such that
// the support foot is still a pose of its part of Φ(s(t_new)) and a new pose of the moving foot
// — sampled in its part of Φ(s(t_new)) — has a free lower box (construction margin) and makes an
// acceptable stance with the support (Def. 6.5.1, exact). Feet alternate; the last footprint is
// a support foot with its centre in the goal disk.
//
// With a StepFeasibility (long_steps.hpp) every step's raw transition is executable: a step of Φ
// that is not (a corner of the admitted set that sampling did not cover) gives way to the next
// candidate that is. Steps beyond Φ: each step also tries landing poses of
// the moving foot's part further along the path than the dichotomy's, where the support foot has
// left its own part: admitted when the raw transition is executable (f_σ, lower boxes, bodies);
// the one furthest along the path wins. The dichotomy's step is kept when none is found, so
// Algorithm 4's guarantee stands.
#include <optional>
#include <string>
#include <vector>

#include "planners/continuous/goal.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::continuous {

class StepFeasibility;

// s(t): the path's states joined linearly, t proportional to the bound on how far a point of
// Φ moves (|Δc| + (1 + δ_max) r/2 |Δθ| + r/2 |Δδ|).
class PathFunction {
 public:
  PathFunction(const ContinuousModel& model, std::vector<PhiConfig> states);
  PhiConfig at(double t) const;
  const std::vector<PhiConfig>& states() const { return states_; }
  double length() const { return total_; }

 private:
  std::vector<PhiConfig> states_;
  std::vector<double> cumulative_;
  double total_ = 0;
};

struct StepsOptions {
  double delta_max = 0.25;  // Δ_max of Algorithm 4, in t
  double epsilon = 1e-3;    // ε of Algorithm 4
  std::size_t max_steps = 2000;
  const StepFeasibility* beyond_phi = nullptr;  // none: Algorithm 4's steps only
  int beyond_times = 24;       // path parameters tried beyond the dichotomy's, furthest first
  int beyond_evaluations = 8;  // raw transitions evaluated per step at most (1-12 ms each)
  int fallback_evaluations = 24;  // when the chosen step of Φ is not executable: candidates evaluated
};

// Which test admitted a footprint: the start, Algorithm 4 (both feet in Φ's parts, Def. 6.5.1), or
// the raw transition beyond Φ (StepFeasibility).
enum class StepSource { start, phi, beyond_phi };
const char* to_string(StepSource source);

struct Footprint {
  robot::Side foot;
  FootPose pose;
  double t = 0;  // s(t) whose part holds it when it is set
  StepSource source = StepSource::start;
};

struct StepsResult {
  bool complete = false;
  std::string failure;               // why the sequence stops, when it is not complete
  std::vector<Footprint> footprints; // footprints[0]: the start's support foot
  std::size_t dichotomy_iterations = 0;
  std::size_t replaced_phi_steps = 0;  // steps of Φ replaced (raw transition not executable)
  std::size_t count(StepSource source) const;  // footprints admitted by that test
};

// The start's support foot is footprints[0]; the other foot is in the air (the via-point
// posture of ENV.json's start), so the first step only needs its own part.
class StepSetter {
 public:
  StepSetter(const Validity& construction, const PathFunction& path, const GoalDisk& goal, Footprint start,
             const StepsOptions& options = {});
  // Sets the next footprint (Algorithm 4); nullopt when the goal is reached or no step is found
  // (then `failure()` says why).
  std::optional<Footprint> next();
  bool done() const { return done_; }
  const std::string& failure() const { return failure_; }
  std::size_t iterations() const { return iterations_; }
  std::size_t replaced() const { return replaced_; }  // steps of Φ replaced, their raw transition not executable

 private:
  // With `executable_budget`: of the admissible poses, the longest-staying one or the one nearest
  // the part's deepest point, if its raw transition is executable (each evaluation decrements
  // *executable_budget).
  std::optional<FootPose> try_step(double t_new, robot::Side moving, bool toward_goal, int* executable_budget = nullptr) const;
  // The landing pose furthest along the path beyond t_found whose raw transition is executable.
  std::optional<std::pair<double, FootPose>> step_beyond_phi(double t_found, robot::Side moving) const;

  const Validity& v_;
  const PathFunction& path_;
  GoalDisk goal_;
  StepsOptions options_;
  double t_ = 0;
  std::optional<Footprint> left_, right_;
  robot::Side support_;
  bool done_ = false;
  std::string failure_;
  std::size_t iterations_ = 0, count_ = 0, replaced_ = 0;
};

StepsResult set_all_steps(const Validity& construction, const PathFunction& path, const GoalDisk& goal,
                          const Footprint& start, const StepsOptions& options = {});

// Each step of the footprints (the moving foot in the support's frame), as wpg::make_walk reads
// them: the first support is footprints[0].foot.
std::vector<wpg::Placement> relative_steps(const std::vector<Footprint>& footprints);

// The independent check of a footprint sequence: every stance (consecutive footprints) is
// acceptable in the exact sense of Def. 6.5.1 (geometry::why_step_infeasible with the interiors
// of E_L, E_R, decided with GMP; the stance alone after a step beyond Φ, whose stance Def. 6.5.1
// does not admit), with `beyond` every step executable (re-evaluated), feet alternate,
// every lower box is free at the construction margin, and the last foot is in the goal disk.
// Empty string when all holds.
std::string check_footprints(const Validity& construction, const std::vector<Footprint>& footprints,
                             const GoalDisk& goal, const StepFeasibility* beyond = nullptr);

}  // namespace footlab::planners::continuous
