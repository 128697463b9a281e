#pragma once
// Phase 1 (§6.7, §6.8): a continuous path of Φ in R² × SO(2) × (-δ_max, δ_max), every state
// valid (validity.hpp, at the planning margin), found by an OMPL planner chosen by name.
// OMPL itself stays inside ompl_problem.cpp and benchmark.cpp.
#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "planners/continuous/goal.hpp"

namespace footlab::planners::continuous {

struct PhaseOneOptions {
  std::string planner = "rrtconnect";
  double time_limit = 5;      // s
  bool simplify = false;      // OMPL's path simplification before phase 2
  bool orient = true;         // turn Φ toward its motion where valid (orient_along_motion)
  double resolution = 0.002;  // OMPL's state validity checking resolution (fraction of the space's extent)
  // The planners' "range": the longest motion one extension of a tree tries, in the space's
  // metric (|Δp| + |Δθ|/2 + (r/2)·|Δδ|, in m), for every planner that has one (all but PRM,
  // PRM* and BIT*). 0: Φ's radius r, about one stride, for the RRT family, whose extensions go
  // the whole range toward a state sampled anywhere: OMPL's default, a fifth of the space's
  // extent (1.47 m in the 4 m room), makes most of them fail in the clutter after many checks;
  // OMPL's default for the planners that sample within the range of a tree's state (KPIECE,
  // SBL, EST: a short range slows their growth) and for LazyPRM (docs/continuous.md).
  double range = 0;
  // Set from another thread: the planner returns as at its time limit (OMPL's termination
  // condition, the time limit or this flag).
  const std::atomic<bool>* stop = nullptr;
};

struct PhaseOneResult {
  bool found = false, exact = false;
  std::string status;            // OMPL's planner status
  std::vector<PhiConfig> path;   // the states of s(t), θ unwrapped along the path
  double time_s = 0, simplify_s = 0;
  std::optional<double> range;   // the planner's range (m), if it has one
  std::size_t validity_checks = 0;
};

// The accepted planner names: rrtconnect, kpiece, prm, sbl (the thesis's four), and rrt,
// bkpiece, lbkpiece, est, lazyprm, rrtstar, prmstar, lazyprmstar, bitstar, informedrrtstar
// (the last five asymptotically optimal: they use the whole time limit).
const std::vector<std::string>& planner_names();
bool is_planner_name(const std::string& name);
bool is_asymptotically_optimal(const std::string& name);

// The validity checker's margin is the caller's (the model's planning margin, §6.7.2).
PhaseOneResult plan_phase_one(const Validity& validity, const PhiConfig& start, const GoalDisk& goal,
                              const PhaseOneOptions& options);

// §6.6 warns that lateral motions of Φ make many small steps: Φ's parts are bands (r - h) / 2
// wide across its axis but a chord long along it. The planners ignore θ's role, so the path is
// post-processed: split into pieces of at most `piece` metres, then inner states turned to the
// direction of motion with δ = 0 — as many as possible, chosen for the whole path by dynamic
// programming so that every segment of the result stays valid (checked at 1 cm / 1° steps);
// start and goal states are kept.
std::vector<PhiConfig> orient_along_motion(const Validity& validity, const std::vector<PhiConfig>& path, double piece = 0.15);
// The segment a -> b is valid at steps of at most 1 cm and 1° (and 0.01 in δ).
bool segment_valid(const Validity& validity, const PhiConfig& a, const PhiConfig& b);

// θ unwrapped: consecutive orientations differ by at most π.
std::vector<PhiConfig> unwrap(std::vector<PhiConfig> path);

}  // namespace footlab::planners::continuous
