#pragma once
// The common case in a few calls, after OMPL's SimpleSetup: a robot, a scene, a transition model
// and a lower-leg mode give a checker; solve() runs one of the planners ("rrt", "rrt-global",
// "astar", "arastar") under a termination condition and returns the plan with its statistics.
// The scene-independent parts (the direct sweeps or the swept volumes) are built once and shared
// between scenes and trials.
#include <memory>
#include <string>
#include <vector>

#include "planners/discrete/lower_legs.hpp"
#include "planners/discrete/planner.hpp"
#include "planners/discrete/rrt.hpp"
#include "planners/discrete/search.hpp"
#include "planners/discrete/step_verifier.hpp"

namespace footlab::planners::discrete {

enum class CollisionMode { direct, points, mesh };
const char* to_string(CollisionMode mode);
CollisionMode parse_collision_mode(const std::string& text, const std::string& where);

// How the lower legs are tested, independently of the scene.
struct LowerLegModel {
  CollisionMode mode = CollisionMode::direct;
  std::shared_ptr<const SweptSign> sign;         // direct and points
  std::shared_ptr<const SweptVolumes> volumes;   // points and mesh
  static LowerLegModel direct(const robot::Robot& robot, const TransitionModel& model, int jobs,
                              double margin = kThesisMargin);
  static LowerLegModel approximate(std::shared_ptr<const SweptVolumes> volumes);
  static LowerLegModel mesh(std::shared_ptr<const SweptVolumes> volumes);
};

// The transitions of swept volumes (the model they were built for).
TransitionModel model_of(const SweptVolumes& volumes);

inline const std::vector<std::string> kPlannerNames{"rrt", "rrt-global", "astar", "arastar"};

struct PlannerSettings {
  double path_factor = kDefaultPathFactor;  // the stop rule's constant (rrt.hpp), also A*'s stop bound
  bool shorten = true;       // the RRT's strict stop rule and shortening (rrt.hpp)
  double turn_weight = ShorteningOptions{}.turn_weight;  // the shortening's steps per radian of turn
  SearchOptions search;      // cell sizes and heuristic for A* and ARA*
};
// InputError naming `where` for an unknown planner.
std::unique_ptr<Planner> make_planner(const std::string& name, const scene::Scene& scene, const TransitionModel& model,
                                      std::uint64_t seed, const PlannerSettings& settings = {},
                                      const std::string& where = "--planner");

struct SolveResult {
  scene::Plan plan;
  Status status = Status::timeout;
  CheckCounts counts;
  std::uint64_t iterations = 0;
  std::vector<AnytimeRecord> anytime;  // ARA*'s published solutions
};

class SimpleSetup {
 public:
  // `point_spacing`: of the obstacle points on the boxes (m); `jobs`: threads for the
  // upper-body boxes.
  SimpleSetup(const robot::Robot& robot, const scene::Scene& scene, TransitionModel model, LowerLegModel legs,
              double point_spacing, int jobs = 1);
  // The same robot, transition model and lower-leg model on another scene: the transitions'
  // upper-body boxes are reused, the scene's obstacle points and FCL boxes made anew (a repair of
  // the replanner builds one per changed scene; nothing mutable is shared with `other`).
  SimpleSetup(const SimpleSetup& other, const scene::Scene& scene);
  SolveResult solve(const std::string& planner, std::uint64_t seed, const Termination& termination,
                    const PlannerSettings& settings = {}) const;
  // A checker of this setup (fresh counts, the exact check of plans included): to check a plan,
  // or for a planner of one's own.
  std::unique_ptr<TransitionChecker> make_checker() const;
  const TransitionModel& model() const { return model_; }
  const robot::Robot& robot() const { return robot_; }
  // Point tests of the lower legs made so far by this setup's checkers (points and direct modes:
  // the calls to the swept-volume sign, the bulk of the checking time; 0 in mesh mode).
  std::uint64_t point_tests() const;
  const ObstaclePoints& points() const { return *points_; }
  const scene::Scene& scene() const { return scene_; }
  // The distance field of this scene and goal (distance_field.hpp), built on the first call (from
  // any thread) and shared by every A* and ARA* of solve() that uses it; `seconds` receives its
  // build time (the building thread's CPU time).
  std::shared_ptr<const DistanceField> distance_field(double* seconds = nullptr) const;

 private:
  void make_lower_legs();
  const robot::Robot& robot_;
  const scene::Scene& scene_;
  TransitionModel model_;
  LowerLegModel legs_;
  double point_spacing_;
  std::shared_ptr<const ObstaclePoints> points_;
  std::shared_ptr<const UpperBodyBoxes> upper_;
  std::shared_ptr<const LowerLegTest> lower_;
  std::shared_ptr<const StepVerifier> verifier_;
  struct FieldCache;
  std::shared_ptr<FieldCache> field_;
};

// Replays a plan against the scene (an independent check, for tests and claims): footprints[0]
// is the start, every step is a transition of the model from the right support foot, every
// footprint follows by delta, every transition is free for `checker`, and a found plan ends in
// the goal. Empty if the plan passes; otherwise what is wrong.
std::optional<std::string> plan_problem(const scene::Plan& plan, const scene::Scene& scene, const TransitionModel& model,
                                        TransitionChecker& checker);

}  // namespace footlab::planners::discrete
