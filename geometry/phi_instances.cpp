#include "geometry/phi_instances.hpp"

#include "geometry/exact_predicates.hpp"
#include "geometry/phi_convert.hpp"
#include "geometry/random_instances.hpp"
#include "support/rng.hpp"

namespace footlab::geometry {

namespace {
std::vector<Vec2> feet_of(const std::vector<Stance>& stances) {
  std::vector<Vec2> feet;
  for (const auto& s : stances) {
    feet.push_back(s.left.p);
    feet.push_back(s.right.p);
  }
  return feet;
}
}  // namespace

SteppingModel claim_model(bool interior) {
  SteppingModel model;
  model.interior = interior;
  // |θ_L - θ_R| <= arccos(4/5) ≈ 36.9°: a constraint with the μ-property (Def. 6.2.1).
  model.constraints.push_back(relative_orientation_at_most(Rational(4, 5)));
  return model;
}

StepsInstance random_steps_instance(bool interior, std::uint64_t seed) {
  SteppingModel model = claim_model(interior);
  support::Rng rng(seed);
  StepsInstance inst;
  inst.plan = random_walk(model, rng, static_cast<int>(rng.between(6, 12)));
  Vec2 lo{1e9, 1e9}, hi{-1e9, -1e9};
  for (Vec2 f : feet_of(inst.plan.stances)) {
    lo = {std::min(lo.x, f.x), std::min(lo.y, f.y)};
    hi = {std::max(hi.x, f.x), std::max(hi.y, f.y)};
  }
  inst.env = random_obstacles_around(rng, lo, hi, 12, 0.15, feet_of(inst.plan.stances), model.params.foot_diameter / 2);
  // Start and goal of the file format: the first and last left foot (free points).
  inst.env.start = exact(inst.plan.stances.front().left.p);
  inst.env.goal = exact(inst.plan.stances.back().left.p);
  return inst;
}

std::optional<PathInstance> random_path_instance(bool interior, std::uint64_t seed) {
  SteppingModel model = claim_model(interior);
  support::Rng rng(seed);
  PhiConfig s{{0, 0}, 0, 0};
  PhiConfig g{{3, rng.uniform(-0.5, 0.5)}, rng.uniform(-0.6, 0.6), interior ? rng.uniform(-0.5, 0.5) : 0.0};
  auto start = random_stance_in(model, rng, s, 0.03, 0.1);
  auto goal = random_stance_in(model, rng, g, 0.03, 0.1);
  if (!start || !goal) return std::nullopt;
  PathInstance inst;
  inst.start = *start;
  inst.goal = *goal;
  inst.env = random_obstacles_around(rng, {-0.5, -1}, {3.5, 1}, 14, 0.15, feet_of({*start, *goal}),
                                     model.params.foot_diameter / 2);
  inst.env.start = exact(start->left.p);
  inst.env.goal = exact(goal->left.p);
  for (int attempt = 0; attempt < 8 && !inst.path; ++attempt) {
    std::vector<PhiConfig> waypoints{s, g};
    if (attempt > 0)
      waypoints.insert(waypoints.begin() + 1, PhiConfig{{rng.uniform(0.5, 2.5), rng.uniform(-0.8, 0.8)},
                                                        rng.uniform(-0.5, 0.5), interior ? rng.uniform(-0.5, 0.5) : 0.0});
    auto cert = certify_phi_path(inst.env, model.params, waypoints, 7);
    if (cert.failure.empty()) inst.path = std::move(cert.path);
  }
  return inst;
}

}  // namespace footlab::geometry
