#pragma once
// OMPL's side of phase 1 (internal: included only by ompl_problem.cpp and benchmark.cpp): the
// compound state space SE2 × R(δ) with a registered default projection, the state validity
// checker, the goal region and the planners by name.
#include <optional>

#include <ompl/base/Planner.h>
#include <ompl/base/StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include "planners/continuous/phase_one.hpp"

namespace footlab::planners::continuous {

namespace ob = ompl::base;
namespace og = ompl::geometric;

PhiConfig to_config(const ob::State* state);
// A SimpleSetup with the space (bounds: the floor; δ in [-δ_max, δ_max]), the checker, the
// resolution, start and goal, the objective (any solution ends the non-optimizing planners).
og::SimpleSetupPtr make_setup(const Validity& validity, const PhiConfig& start, const GoalDisk& goal,
                              const PhaseOneOptions& options);
// The planner of that name, its "range" (if it has one) set to `range` (0: OMPL's default).
ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si, double range);
// The range for that planner (PhaseOneOptions::range): the one requested (> 0), else Φ's radius
// for the RRT family, else 0 (OMPL's default).
double extension_range(const std::string& planner, double requested, const ContinuousModel& model);
// The planner's "range" parameter, if it has one.
std::optional<double> range_of(const ob::Planner& planner);
// OMPL's solution path as configurations.
std::vector<PhiConfig> solution_configs(const og::PathGeometric& path);

}  // namespace footlab::planners::continuous
