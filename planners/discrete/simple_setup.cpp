#include "planners/discrete/simple_setup.hpp"

#include <cmath>
#include <mutex>
#include <numbers>

#include "planners/discrete/rrt.hpp"
#include "planners/scene/surface_points.hpp"
#include "support/cpu_time.hpp"
#include "support/error.hpp"

namespace footlab::planners::discrete {

const char* to_string(CollisionMode mode) {
  switch (mode) {
    case CollisionMode::direct: return "direct";
    case CollisionMode::points: return "points";
    case CollisionMode::mesh: return "mesh";
  }
  return "?";
}

CollisionMode parse_collision_mode(const std::string& text, const std::string& where) {
  if (text == "direct") return CollisionMode::direct;
  if (text == "points") return CollisionMode::points;
  if (text == "mesh") return CollisionMode::mesh;
  throw InputError(where, "expected points, mesh or direct, got '" + text + "'");
}

LowerLegModel LowerLegModel::direct(const robot::Robot& robot, const TransitionModel& model, int jobs, double margin) {
  LowerLegModel m;
  m.mode = CollisionMode::direct;
  m.sign = std::make_shared<DirectSign>(robot, model, margin, 0, jobs);
  return m;
}

LowerLegModel LowerLegModel::approximate(std::shared_ptr<const SweptVolumes> volumes) {
  LowerLegModel m;
  m.mode = CollisionMode::points;
  m.sign = std::make_shared<ApproximateSign>(volumes);
  m.volumes = std::move(volumes);
  return m;
}

LowerLegModel LowerLegModel::mesh(std::shared_ptr<const SweptVolumes> volumes) {
  LowerLegModel m;
  m.mode = CollisionMode::mesh;
  m.volumes = std::move(volumes);
  return m;
}

TransitionModel model_of(const SweptVolumes& volumes) { return volumes.model(); }

std::unique_ptr<Planner> make_planner(const std::string& name, const scene::Scene& scene, const TransitionModel& model,
                                      std::uint64_t seed, const PlannerSettings& settings, const std::string& where) {
  if (name == "rrt" || name == "rrt-global")
    return std::make_unique<Rrt>(
        RrtOptions{name == "rrt", settings.path_factor, seed, settings.shorten, settings.turn_weight, settings.search.field});
  if (name == "astar") {
    SearchOptions o = settings.search;
    o.inflations = {1.0};
    o.stop_cost = static_cast<double>(step_bound(scene, model, settings.path_factor));
    return std::make_unique<LatticeSearch>("astar", o);
  }
  if (name == "arastar") {
    SearchOptions o = settings.search;
    o.inflations = arastar_options().inflations;
    o.stop_cost.reset();
    return std::make_unique<LatticeSearch>("arastar", o);
  }
  throw InputError(where, "unknown planner '" + name + "' (rrt, rrt-global, astar, arastar)");
}

struct SimpleSetup::FieldCache {
  std::mutex mutex;
  std::shared_ptr<const DistanceField> field;
  double seconds = 0;
};

std::shared_ptr<const DistanceField> SimpleSetup::distance_field(double* seconds) const {
  std::lock_guard<std::mutex> lock(field_->mutex);
  if (!field_->field) {
    const double t0 = support::thread_cpu_seconds();
    field_->field = std::make_shared<const DistanceField>(scene_, robot_, model_);
    field_->seconds = support::thread_cpu_seconds() - t0;
  }
  if (seconds) *seconds = field_->seconds;
  return field_->field;
}

SimpleSetup::SimpleSetup(const robot::Robot& robot, const scene::Scene& scene, TransitionModel model, LowerLegModel legs,
                         double point_spacing, int jobs)
    : robot_(robot), scene_(scene), model_(std::move(model)), legs_(std::move(legs)), point_spacing_(point_spacing),
      points_(std::make_shared<ObstaclePoints>(scene::surface_points(scene, point_spacing))),
      upper_(std::make_shared<UpperBodyBoxes>(robot, scene, model_, kHrp2Height, 0, jobs)),
      field_(std::make_shared<FieldCache>()) {
  make_lower_legs();
}

SimpleSetup::SimpleSetup(const SimpleSetup& other, const scene::Scene& scene)
    : robot_(other.robot_), scene_(scene), model_(other.model_), legs_(other.legs_), point_spacing_(other.point_spacing_),
      points_(std::make_shared<ObstaclePoints>(scene::surface_points(scene, point_spacing_))),
      upper_(std::make_shared<UpperBodyBoxes>(*other.upper_, scene)),
      field_(std::make_shared<FieldCache>()) {
  make_lower_legs();
}

void SimpleSetup::make_lower_legs() {
  verifier_ = std::make_shared<StepVerifier>(robot_, scene_, model_);
  if (legs_.mode == CollisionMode::mesh)
    lower_ = std::make_shared<MeshLowerLegs>(*legs_.volumes, scene_);
  else
    lower_ = std::make_shared<PointLowerLegs>(points_, legs_.sign);
}

std::uint64_t SimpleSetup::point_tests() const {
  const auto* points = dynamic_cast<const PointLowerLegs*>(lower_.get());
  return points ? points->point_tests() : 0;
}

std::unique_ptr<TransitionChecker> SimpleSetup::make_checker() const {
  auto checker = std::make_unique<TransitionChecker>(robot_, scene_, model_, lower_, upper_);
  checker->set_verifier(verifier_);
  return checker;
}

SolveResult SimpleSetup::solve(const std::string& planner, std::uint64_t seed, const Termination& termination,
                               const PlannerSettings& settings) const {
  const auto checker = make_checker();
  // The field is built once per setup: A* and ARA* with Heuristic::distance_field take it as
  // their heuristic, the RRT's shortening for its order.
  PlannerSettings with_field = settings;
  const bool search = planner == "astar" || planner == "arastar";
  if (!with_field.search.field && (search ? with_field.search.heuristic == Heuristic::distance_field : settings.shorten))
    with_field.search.field = distance_field();
  auto p = make_planner(planner, scene_, model_, seed, with_field);
  p->setup({&scene_, &robot_, checker.get()});
  SolveResult r;
  r.status = p->solve(termination);
  r.plan = p->plan();
  r.counts = checker->counts();
  r.iterations = p->iterations();
  if (auto* search = dynamic_cast<const LatticeSearch*>(p.get())) r.anytime = search->published();
  return r;
}

std::optional<std::string> plan_problem(const scene::Plan& plan, const scene::Scene& scene, const TransitionModel& model,
                                        TransitionChecker& checker) {
  if (plan.footprints.size() != plan.steps.size() + 1) return "footprints and steps do not match";
  const scene::Footprint& first = plan.footprints[0];
  if (first.foot != scene.start.foot || first.x != scene.start.x || first.y != scene.start.y ||
      first.theta_deg != scene.start.theta_deg)
    return "footprints[0] is not the start";
  for (std::size_t k = 0; k < plan.steps.size(); ++k) {
    const scene::Footprint& from = plan.footprints[k];
    const scene::Step& s = plan.steps[k];
    // The transition of the model this step is (exactly: the plan stores the model's values),
    // bringing down the swing the previous one raised, and raising the next step's.
    const double down = s.swing_height > 0 ? s.swing_height : model.start_height;
    const double up = k + 1 < plan.steps.size() ? plan.steps[k + 1].swing_height : plan.final_swing_height;
    const std::optional<std::size_t> index = model.find(s, from.foot, {down, up > 0 ? up : model.start_height});
    if (!index) return "steps[" + std::to_string(k) + "] is not a transition of the model";
    const scene::Footprint to = scene::successor(from, s);
    const scene::Footprint& got = plan.footprints[k + 1];
    if (to.foot != got.foot || std::abs(to.x - got.x) > 1e-9 || std::abs(to.y - got.y) > 1e-9)
      return "footprints[" + std::to_string(k + 1) + "] is not delta of the previous one";
    if (!checker.free(from, *index)) return "steps[" + std::to_string(k) + "] collides";
  }
  if (plan.found && !scene.reaches_goal(plan.footprints.back().x, plan.footprints.back().y))
    return "the last footprint is not in the goal";
  return std::nullopt;
}

}  // namespace footlab::planners::discrete
