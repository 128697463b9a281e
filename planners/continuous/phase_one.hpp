#pragma once
// Phase 1 (§6.7, §6.8): a continuous path of Φ in R² × SO(2) × (-δ_max, δ_max), every state
// valid (validity.hpp, at the planning margin), found by an OMPL planner chosen by name.
// OMPL itself stays inside ompl_problem.cpp and benchmark.cpp.
#include <string>
#include <vector>

#include "planners/continuous/goal.hpp"

namespace footlab::planners::continuous {

struct PhaseOneOptions {
  std::string planner = "rrtconnect";
  double time_limit = 5;      // s
  bool simplify = false;      // OMPL's path simplification before phase 2
  double resolution = 0.002;  // OMPL's state validity checking resolution (fraction of the space's extent)
};

struct PhaseOneResult {
  bool found = false, exact = false;
  std::string status;            // OMPL's planner status
  std::vector<PhiConfig> path;   // the states of s(t), θ unwrapped along the path
  double time_s = 0, simplify_s = 0;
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

// θ unwrapped: consecutive orientations differ by at most π.
std::vector<PhiConfig> unwrap(std::vector<PhiConfig> path);

}  // namespace footlab::planners::continuous
