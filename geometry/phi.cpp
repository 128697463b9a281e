#include "geometry/phi.hpp"

#include <cmath>

#include "geometry/exact_predicates.hpp"

namespace footlab::geometry {

namespace {

struct Direction {
  Rational x, y;  // the exact rational direction of an orientation
  Rational norm2() const { return x * x + y * y; }
};
Direction direction(double theta) {
  return {rational_from_double(std::cos(theta)), rational_from_double(std::sin(theta))};
}

// value >= k |u| (or >), k >= 0, decided exactly from |u|².
bool at_least_scaled(const Rational& value, const Rational& k, const Rational& u2, bool strict) {
  if (k == 0) return strict ? value > 0 : value >= 0;
  if (value < 0 || (strict && value == 0)) return false;
  Rational lhs = value * value, rhs = k * k * u2;
  return strict ? lhs > rhs : lhs >= rhs;
}

bool within(const RationalPoint& a, const RationalPoint& b, const Rational& radius, bool strict) {
  Rational d2 = squared_distance(a, b), r2 = radius * radius;
  return strict ? d2 < r2 : d2 <= r2;
}

bool same_pose(const FootPose& a, const FootPose& b) {
  return a.p.x == b.p.x && a.p.y == b.p.y && a.theta == b.theta;
}

Rational part_scale(const PhiConfig& config, Part part) {
  Rational delta = rational_from_double(config.delta);
  return part == Part::left ? Rational(1 - delta) : Rational(1 + delta);
}

}  // namespace

bool in_E_R(const PhiParams& params, const FootPose& left, Vec2 p, bool strict) {
  Direction u = direction(left.theta);
  RationalPoint a = exact(left.p), q = exact(p);
  Rational value = u.y * (q.x - a.x) - u.x * (q.y - a.y);
  return at_least_scaled(value, params.h, u.norm2(), strict) && within(a, q, params.r, strict);
}

bool in_E_L(const PhiParams& params, const FootPose& right, Vec2 p, bool strict) {
  Direction u = direction(right.theta);
  RationalPoint a = exact(right.p), q = exact(p);
  Rational value = -u.y * (q.x - a.x) + u.x * (q.y - a.y);
  return at_least_scaled(value, params.h, u.norm2(), strict) && within(a, q, params.r, strict);
}

bool in_part(const PhiParams& params, const PhiConfig& config, Part part, Vec2 p) {
  Rational scale = part_scale(config, part);
  if (scale <= 0) return false;
  Direction u = direction(config.theta);
  RationalPoint c = exact(config.c), q = exact(p);
  if (!within(c, q, scale * params.r / 2, false)) return false;
  Rational value = -u.y * (q.x - c.x) + u.x * (q.y - c.y);  // n·(p - c), n = left normal
  if (part == Part::right) value = -value;
  return at_least_scaled(value, scale * params.h / 2, u.norm2(), false);
}

double part_depth(const PhiParams& params, const PhiConfig& config, Part part, Vec2 p) {
  double scale = part == Part::left ? 1 - config.delta : 1 + config.delta;
  Vec2 n{-std::sin(config.theta), std::cos(config.theta)};
  double along = dot(n, p - config.c) * (part == Part::left ? 1 : -1);
  return std::min(scale * params.r_d() / 2 - distance(p, config.c), along - scale * params.h_d() / 2);
}

StanceConstraint relative_orientation_at_most(Rational cos_bound) {
  return [cos_bound](const Stance& s) {
    Direction a = direction(s.left.theta), b = direction(s.right.theta);
    Rational d = a.x * b.x + a.y * b.y;
    return at_least_scaled(d, cos_bound, a.norm2() * b.norm2(), false);
  };
}

bool stance_acceptable(const SteppingModel& model, const Stance& s) {
  if (!in_E_R(model.params, s.left, s.right.p, model.interior)) return false;
  if (!in_E_L(model.params, s.right, s.left.p, model.interior)) return false;
  for (const auto& c : model.constraints)
    if (!c(s)) return false;
  return true;
}

std::string why_step_infeasible(const SteppingModel& model, const Stance& a, const Stance& b,
                                const std::optional<PhiConfig>& witness) {
  bool left_support = same_pose(a.left, b.left);
  if (!left_support && !same_pose(a.right, b.right)) return "both feet move";
  if (!stance_acceptable(model, a)) return "the initial stance is not acceptable (points 1, 2, 5)";
  if (!stance_acceptable(model, b)) return "the final stance is not acceptable (points 3, 4, 5)";
  if (model.interior) return "";
  if (!witness) return "no configuration of Φ given for point 6";
  const PhiParams& p = model.params;
  Part support = left_support ? Part::left : Part::right;
  Part swing = left_support ? Part::right : Part::left;
  Vec2 support_p = left_support ? a.left.p : a.right.p;
  Vec2 from = left_support ? a.right.p : a.left.p, to = left_support ? b.right.p : b.left.p;
  if (!in_part(p, *witness, support, support_p) || !in_part(p, *witness, swing, from) ||
      !in_part(p, *witness, swing, to))
    return "the witness configuration of Φ does not hold the three feet (point 6)";
  if (witness->delta != 0) return "Def. 6.2.2 uses Φ without homothety (δ = 0)";
  return "";
}

bool stance_collision_free(const Environment& env, const PhiParams& params, const Stance& s) {
  Rational r2 = params.foot_diameter * params.foot_diameter / 4;
  return disk_free(env, exact(s.left.p), r2) && disk_free(env, exact(s.right.p), r2);
}

std::string check_step_plan(const Environment& env, const SteppingModel& model, const StepPlan& plan) {
  if (plan.stances.empty()) return "no stances";
  if (!model.interior && plan.witnesses.size() + 1 != plan.stances.size())
    return "one witness configuration per step is needed (Def. 6.2.2 point 6)";
  for (size_t k = 0; k < plan.stances.size(); ++k) {
    if (!stance_collision_free(env, model.params, plan.stances[k]))
      return "stance " + std::to_string(k) + " is in collision";
    if (k == 0) continue;
    std::optional<PhiConfig> w;
    if (!model.interior) w = plan.witnesses[k - 1];
    if (auto why = why_step_infeasible(model, plan.stances[k - 1], plan.stances[k], w); !why.empty())
      return "step " + std::to_string(k) + ": " + why;
  }
  return "";
}

double motion_bound(const PhiParams& params, const PhiConfig& a, const PhiConfig& b) {
  double dmax = std::max(std::abs(a.delta), std::abs(b.delta));
  return distance(a.c, b.c) +
         params.r_d() / 2 * (std::abs(a.delta - b.delta) + (1 + dmax) * std::abs(a.theta - b.theta));
}

bool witness_holds(const PhiParams& params, const PhiConfig& a, const PhiConfig& b, Part part, Vec2 p) {
  auto scale = [part](const PhiConfig& c) { return part == Part::left ? 1 - c.delta : 1 + c.delta; };
  double s0 = scale(a), s1 = scale(b), smin = std::min(s0, s1);
  if (smin <= 0) return false;
  double v0 = distance(p, a.c), dc = distance(a.c, b.c), dtheta = std::abs(b.theta - a.theta);
  double drift = (dc + v0 * dtheta) / smin + v0 * std::abs(1 / s1 - 1 / s0);
  return part_depth(params, a, part, p) / s0 >= 1.01 * drift + 1e-9;
}

std::string check_phi_path(const Environment& env, const PhiParams& params, const PhiPath& path) {
  if (path.configs.empty()) return "empty path";
  if (path.witnesses.size() + 1 != path.configs.size()) return "one witness pair per segment is needed";
  Rational r2 = params.foot_diameter * params.foot_diameter / 4;
  for (size_t k = 0; k + 1 < path.configs.size(); ++k) {
    const auto &a = path.configs[k], &b = path.configs[k + 1];
    if (std::abs(a.delta) >= 1 || std::abs(b.delta) >= 1) return "δ outside (-1, 1) at segment " + std::to_string(k);
    auto [l, r] = path.witnesses[k];
    if (!in_part(params, a, Part::left, l) || !in_part(params, a, Part::right, r))
      return "a witness foot of segment " + std::to_string(k) + " is outside its part";
    if (!disk_free(env, exact(l), r2) || !disk_free(env, exact(r), r2))
      return "a witness foot of segment " + std::to_string(k) + " is in collision";
    if (!witness_holds(params, a, b, Part::left, l) || !witness_holds(params, a, b, Part::right, r))
      return "the witness feet of segment " + std::to_string(k) + " are not deep enough in Φ_L / Φ_R";
  }
  return "";
}

std::vector<Vec2> part_outline(const PhiParams& params, const PhiConfig& config, Part part, int samples) {
  double scale = part == Part::left ? 1 - config.delta : 1 + config.delta;
  double radius = scale * params.r_d() / 2, offset = scale * params.h_d() / 2;
  double a = std::asin(std::min(1.0, offset / radius));
  double from = part == Part::left ? a : M_PI + a, to = part == Part::left ? M_PI - a : 2 * M_PI - a;
  std::vector<Vec2> out;
  for (int k = 0; k <= samples; ++k) {
    double t = from + (to - from) * k / samples;
    out.push_back(config.c + rotate({radius * std::cos(t), radius * std::sin(t)}, config.theta));
  }
  return out;
}

}  // namespace footlab::geometry
