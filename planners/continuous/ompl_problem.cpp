#include "planners/continuous/ompl_problem.hpp"
#include "planners/continuous/pipeline.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <locale>
#include <mutex>
#include <sstream>

#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "support/error.hpp"

namespace footlab::planners::continuous {

namespace {

const ob::SE2StateSpace::StateType& se2(const ob::State* s) {
  return *s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
}
double& delta_of(ob::State* s) { return s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0]; }

void from_config(const PhiConfig& c, ob::State* s) {
  auto* p = s->as<ob::CompoundState>()->as<ob::SE2StateSpace::StateType>(0);
  p->setXY(c.c.x, c.c.y);
  p->setYaw(std::remainder(c.theta, 2 * M_PI));
  delta_of(s) = c.delta;
}

// The default projection (KPIECE1, SBL, ...): Φ's centre, cells of r/2.
class CentreProjection : public ob::ProjectionEvaluator {
 public:
  CentreProjection(const ob::StateSpace* space, double cell) : ob::ProjectionEvaluator(space), cell_(cell) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {cell_, cell_}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    projection[0] = se2(state).getX();
    projection[1] = se2(state).getY();
  }

 private:
  double cell_;
};

class PhiValidityChecker : public ob::StateValidityChecker {
 public:
  PhiValidityChecker(const ob::SpaceInformationPtr& si, const Validity& v) : ob::StateValidityChecker(si), v_(v) {}
  bool isValid(const ob::State* state) const override { return v_.valid(to_config(state)); }

 private:
  const Validity& v_;
};

// The goal region of goal.hpp; goals are proposed with the goal's centre at the deepest point
// of either part, random orientation, and kept when they satisfy the goal.
class PhiGoal : public ob::GoalSampleableRegion {
 public:
  PhiGoal(const ob::SpaceInformationPtr& si, const Validity& v, GoalDisk goal)
      : ob::GoalSampleableRegion(si), v_(v), goal_(goal) {
    setThreshold(1e-4);  // OMPL tests distance < threshold; ours is 0 when satisfied, >= 1e-3 otherwise
  }
  double distanceGoal(const ob::State* state) const override {
    const PhiConfig c = to_config(state);
    if (goal_foot(v_, c, goal_)) return 0;
    const double depth = std::max(part_depth(v_.model().phi, c, Part::left, goal_.centre),
                                  part_depth(v_.model().phi, c, Part::right, goal_.centre));
    return std::max(-depth, 0.0) + 1e-3;  // positive: not satisfied
  }
  void sampleGoal(ob::State* state) const override {
    std::lock_guard<std::mutex> lock(mutex_);
    for (int attempt = 0; attempt < 64; ++attempt) {
      const Part part = rng_.uniformBool() ? Part::left : Part::right;
      const PhiConfig c = goal_config(v_.model(), goal_, part, rng_.uniformReal(-M_PI, M_PI));
      from_config(c, state);
      if (goal_foot(v_, c, goal_)) return;
    }
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

 private:
  const Validity& v_;
  GoalDisk goal_;
  mutable ompl::RNG rng_;
  mutable std::mutex mutex_;
};

struct PlannerEntry {
  const char* name;
  bool optimal;
  ob::PlannerPtr (*make)(const ob::SpaceInformationPtr&);
  // Its extensions go the whole range toward a state sampled anywhere (the RRT family), rather
  // than to a state sampled within the range of a tree's state (KPIECE, SBL, EST) or along a
  // roadmap's edges (the PRMs).
  bool extends_by_range = false;
};
template <class P>
ob::PlannerPtr make(const ob::SpaceInformationPtr& si) {
  return std::make_shared<P>(si);
}
const std::vector<PlannerEntry>& entries() {
  static const std::vector<PlannerEntry> e = {
      {"rrtconnect", false, make<og::RRTConnect>, true}, {"kpiece", false, make<og::KPIECE1>},
      {"prm", false, make<og::PRM>},                     {"sbl", false, make<og::SBL>},
      {"rrt", false, make<og::RRT>, true},               {"bkpiece", false, make<og::BKPIECE1>},
      {"lbkpiece", false, make<og::LBKPIECE1>},          {"est", false, make<og::EST>},
      {"lazyprm", false, make<og::LazyPRM>},             {"rrtstar", true, make<og::RRTstar>, true},
      {"prmstar", true, make<og::PRMstar>},              {"lazyprmstar", true, make<og::LazyPRMstar>},
      {"bitstar", true, make<og::BITstar>},              {"informedrrtstar", true, make<og::InformedRRTstar>, true},
  };
  return e;
}
const PlannerEntry* find_entry(const std::string& name) {
  for (const PlannerEntry& e : entries())
    if (name == e.name) return &e;
  return nullptr;
}

}  // namespace

PhiConfig to_config(const ob::State* s) {
  const auto& p = se2(s);
  return {{p.getX(), p.getY()}, p.getYaw(), s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0]};
}

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const PlannerEntry& e : entries()) n.push_back(e.name);
    return n;
  }();
  return names;
}
bool is_planner_name(const std::string& name) { return find_entry(name) != nullptr; }
bool is_asymptotically_optimal(const std::string& name) {
  const PlannerEntry* e = find_entry(name);
  return e && e->optimal;
}

ob::PlannerPtr make_planner(const std::string& name, const ob::SpaceInformationPtr& si, double range) {
  const PlannerEntry* e = find_entry(name);
  if (!e) throw InputError("--planner", "unknown planner '" + name + "'");
  ob::PlannerPtr p = e->make(si);
  if (range > 0 && p->params().hasParam("range")) {
    std::ostringstream text;
    text.imbue(std::locale::classic());
    text << std::setprecision(std::numeric_limits<double>::max_digits10) << range;
    if (!p->params().setParam("range", text.str())) throw InternalError("OMPL refused range " + text.str());
  }
  return p;
}

double extension_range(const std::string& planner, double requested, const ContinuousModel& model) {
  if (requested > 0) return requested;
  const PlannerEntry* e = find_entry(planner);
  return e && e->extends_by_range ? model.phi.r : 0;
}

std::optional<double> range_of(const ob::Planner& planner) {
  std::string value;
  if (!planner.params().getParam("range", value)) return std::nullopt;
  return std::stod(value);
}

og::SimpleSetupPtr make_setup(const Validity& v, const PhiConfig& start, const GoalDisk& goal,
                              const PhaseOneOptions& options) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);  // our status says what happened
  const ContinuousModel& m = v.model();
  const Obstacles& o = v.obstacles();
  auto plane = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, o.xmin), bounds.setHigh(0, o.xmax), bounds.setLow(1, o.ymin), bounds.setHigh(1, o.ymax);
  plane->setBounds(bounds);
  auto delta = std::make_shared<ob::RealVectorStateSpace>(1);
  delta->setBounds(-m.phi.delta_max - 1e-12, m.phi.delta_max + 1e-12);
  // A change of δ by 1 moves the parts' points by up to r/2 (Fig. 6.11): its weight in the metric.
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(plane, 1.0);
  space->addSubspace(delta, m.phi.r / 2);
  space->registerDefaultProjection(std::make_shared<CentreProjection>(space.get(), m.phi.r / 2));
  auto ss = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr si = ss->getSpaceInformation();
  ss->setStateValidityChecker(std::make_shared<PhiValidityChecker>(si, v));
  si->setStateValidityCheckingResolution(options.resolution);
  ob::ScopedState<> s(space);
  from_config(start, s.get());
  ss->addStartState(s);
  ss->setGoal(std::make_shared<PhiGoal>(si, v, goal));
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  if (!is_asymptotically_optimal(options.planner))
    objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
  ss->setOptimizationObjective(objective);
  ss->setPlanner(make_planner(options.planner, si, extension_range(options.planner, options.range, m)));
  return ss;
}

std::vector<PhiConfig> solution_configs(const og::PathGeometric& path) {
  std::vector<PhiConfig> out;
  for (std::size_t i = 0; i < path.getStateCount(); ++i) out.push_back(to_config(path.getState(i)));
  return unwrap(out);
}

std::vector<PhiConfig> unwrap(std::vector<PhiConfig> path) {
  for (std::size_t i = 1; i < path.size(); ++i)
    path[i].theta = path[i - 1].theta + std::remainder(path[i].theta - path[i - 1].theta, 2 * M_PI);
  return path;
}

PhaseOneResult plan_phase_one(const Validity& v, const PhiConfig& start, const GoalDisk& goal,
                              const PhaseOneOptions& options) {
  PhaseOneResult r;
  const std::size_t checks0 = v.stats().checks;
  og::SimpleSetupPtr ss = make_setup(v, start, goal, options);
  const auto t0 = std::chrono::steady_clock::now();
  const std::atomic<bool>* stop = options.stop;
  const ob::PlannerStatus status =
      stop ? ss->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(options.time_limit),
                                                          ob::PlannerTerminationCondition([stop] { return stop->load(); })))
           : ss->solve(options.time_limit);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.status = status.asString();
  r.exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  r.found = r.exact;
  if (r.found) {
    if (options.simplify) {
      const auto t1 = std::chrono::steady_clock::now();
      ss->simplifySolution();
      r.simplify_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    }
    r.path = solution_configs(ss->getSolutionPath());
    if (options.orient) {
      const auto t1 = std::chrono::steady_clock::now();
      r.path = orient_along_motion(v, r.path);
      r.simplify_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
    }
  }
  r.validity_checks = v.stats().checks - checks0;
  r.range = range_of(*ss->getPlanner());
  return r;
}

}  // namespace footlab::planners::continuous

namespace footlab::planners::continuous {
void seed_ompl(std::uint64_t seed) { ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed % 0xfffffffeu + 1)); }  // OMPL refuses 0
}  // namespace footlab::planners::continuous
