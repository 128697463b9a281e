#pragma once
// The planner side of §5.4: told of every change of the scene, it checks the part of the motion
// not executed yet, and when it collides (or misses a moved goal) repairs it: every step that has
// started, or that starts before the new motion can reach the controller, is kept; from the first
// changeable step it plans to the goal and back onto the old plan after the collision, keeps the
// better, unsmooths the overlaps from the change on and resmooths the first of them (the
// independence of half-steps makes this local); when idle it smooths the next raw overlap.
// Single-threaded: one Replanner per planner thread, nothing mutable shared with another.
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "planners/discrete/simple_setup.hpp"
#include "planners/replanning/motion.hpp"
#include "planners/replanning/scenario.hpp"

namespace footlab::planners::replanning {

// The work of one planner job, for the deterministic cost model of the simulated clock.
struct Work {
  std::uint64_t transition_checks = 0;  // transitions checked by the RRT and the validations
  std::uint64_t search_checks = 0;      // transitions checked by A* and ARA*
  std::uint64_t point_tests = 0;        // obstacle points tested against the lower legs' sweeps
  std::uint64_t motion_samples = 0;     // samples of the real-body and kinematic checks
  std::uint64_t setups = 0;             // scenes prepared (obstacle points, FCL boxes)
  double wall_s = 0;                    // measured
  Work& operator+=(const Work& o);
};

// Simulated time charged for a job: a linear model of its counted work, so that a run does not
// depend on the machine's load. Fitted to the fastest measured wall times of jobs on the build
// machine (the lower envelope: the machine is shared; docs/replanning.md); the lower legs' point tests (direct distances to the
// bodies over a transition's samples) dominate near obstacles. The point test's constant was
// rescaled (15 -> 5.2 us) by the measured ratio of the sign test that stops at the first body
// within the margin to the exact minimum it replaced (bench_planners_replanning sign_test/*).
struct CostModel {
  double per_check_s = 5.5e-6, per_search_check_s = 5e-7, per_point_test_s = 5.2e-6, per_sample_s = 1.2e-6,
         per_setup_s = 2e-3;
  double seconds(const Work& w) const {
    return per_check_s * double(w.transition_checks) + per_search_check_s * double(w.search_checks) +
           per_point_test_s * double(w.point_tests) + per_sample_s * double(w.motion_samples) +
           per_setup_s * double(w.setups);
  }
};

// A new motion for the controller's buffer, equal to the current one before splice_t.
struct Handover {
  Motion motion;
  double splice_t = 0;
  std::string kind;  // "goal", "rejoin", "resmooth", "stop" (a repair); "smooth", "improve" (idle)
  std::size_t first_step = 0;      // the first step replaced (repairs)
  std::size_t replaced_steps = 0;  // old steps from first_step on
  std::size_t new_steps = 0;       // steps from first_step on in the new motion
};

class Replanner {
 public:
  // `base`: the robot, model and lower-leg model (its scene is not used); the planner's seeds
  // derive from `seed`.
  Replanner(const discrete::SimpleSetup& base, RepairSettings settings, std::uint64_t seed);

  // The first plan, before the robot moves (not charged): planned and fully smoothed. Empty
  // when no plan reaches the goal.
  std::optional<Motion> initial(const scene::Scene& world, Work& work);
  // Is the part of `motion` after t free in `world` (its real bodies), and does it reach the goal?
  bool still_valid(const Motion& motion, const scene::Scene& world, double t, Work& work);
  // A repair of `motion` at time t, changing nothing before t + commit_s; a "stop" handover
  // (the changeable steps dropped, the robot stopping in double support) when no plan is found;
  // empty when nothing can be changed any more.
  std::optional<Handover> repair(const Motion& motion, const scene::Scene& world, double t, Work& work);
  // Idle time: the next overlap not searched yet, smoothed (changing nothing before
  // t + commit_s). Empty when every overlap has been searched.
  std::optional<Handover> smooth_next(const Motion& motion, const scene::Scene& world, double t, Work& work);
  // Idle time, every overlap searched: the rest of the path planned again by the improver from
  // the first step starting after t + improve_commit_s; a handover if it has fewer steps.
  std::optional<Handover> improve(const Motion& motion, const scene::Scene& world, double t, Work& work);

  const RepairSettings& settings() const { return settings_; }

 private:
  struct Candidate;
  // One query from `from` to `goal`: the improver or the repair planner, with its iterations
  // reported in `iterations`, a budget other than the settings' (`max_iterations`) and the seed of
  // query number `query_index` instead of the next one.
  std::optional<scene::Plan> plan_from(const discrete::SimpleSetup& setup, const scene::Scene& world,
                                       const scene::Footprint& from, const scene::Goal& goal, Work& work,
                                       bool improver = false, std::uint64_t* iterations = nullptr,
                                       std::optional<std::uint64_t> max_iterations = std::nullopt,
                                       std::optional<std::uint64_t> query_index = std::nullopt);
  // `motion` with its steps from `keep` replaced by `tail`, the first overlaps from the change
  // resmoothed; empty if (when `check`) its bodies meet a box after `commit`.
  std::optional<Handover> splice(const Motion& motion, const scene::Scene& ws, std::size_t keep,
                                 const std::vector<scene::Step>& tail, const std::string& kind, double commit,
                                 bool check, Work& work);
  bool motion_free_after(const Motion& motion, const scene::Scene& world, double t, Work& work);
  bool transitions_free(const discrete::SimpleSetup& setup, const std::vector<scene::Footprint>& footprints,
                        const std::vector<scene::Step>& steps, std::size_t from, Work& work);
  // Smooths overlaps [first, last) of `m` in order, none moving a half-step before `commit`.
  void resmooth(Motion& m, const scene::Scene& world, std::size_t first, std::size_t last, double commit, Work& work);

  const discrete::SimpleSetup& base_;
  RepairSettings settings_;
  std::uint64_t seed_;
  std::uint64_t queries_ = 0;
};

// The index of `step` among the transitions of `model` from `support` (exact match), if any.
std::optional<std::size_t> transition_index(const discrete::TransitionModel& model, Side support,
                                            const scene::Step& step);

}  // namespace footlab::planners::replanning
