#include "geometry/phi_convert.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/exact_predicates.hpp"
#include "support/error.hpp"

namespace footlab::geometry {

namespace {

bool same_pose(const FootPose& a, const FootPose& b) {
  return a.p.x == b.p.x && a.p.y == b.p.y && a.theta == b.theta;
}

double unwrap_near(double angle, double reference) {
  while (angle - reference > M_PI) angle -= 2 * M_PI;
  while (angle - reference < -M_PI) angle += 2 * M_PI;
  return angle;
}

Vec2 lerp(Vec2 a, Vec2 b, double s) { return a + s * (b - a); }
double lerp(double a, double b, double s) { return a + s * (b - a); }

// The motion of Φ about two fixed feet A (held in Φ_L) and B (held in Φ_R), described in Φ's
// frame by the body positions of the feet (|pa - pb| = |AB|) and δ.
struct BodyPose {
  Vec2 pa, pb;
  double delta = 0;
};

struct FootPair {
  Vec2 a, b;  // world positions of the left and right foot
  double length() const { return distance(a, b); }
  double world_angle() const { return std::atan2(a.y - b.y, a.x - b.x); }
};

BodyPose body_pose(const FootPair& feet, const PhiConfig& config) {
  return {rotate(feet.a - config.c, -config.theta), rotate(feet.b - config.c, -config.theta), config.delta};
}

PhiConfig world_config(const FootPair& feet, const BodyPose& pose) {
  double theta = feet.world_angle() - std::atan2(pose.pa.y - pose.pb.y, pose.pa.x - pose.pb.x);
  return {feet.a - rotate(pose.pa, theta), theta, pose.delta};
}

// The upright position of AB in Φ's frame for a given δ: A on the vertical axis, B below it,
// A at the middle of the heights that keep A in Φ_L and B in Φ_R (an interval whose ends are
// linear in δ, so it moves continuously with δ).
BodyPose upright(const PhiParams& params, const FootPair& feet, double delta) {
  const double r = params.r_d(), h = params.h_d(), l = feet.length();
  double lo = std::max((1 - delta) * h / 2, l - (1 + delta) * r / 2);
  double hi = std::min((1 - delta) * r / 2, l - (1 + delta) * h / 2);
  double ay = 0.5 * (lo + hi);
  return {{0, ay}, {0, ay - l}, delta};
}

// From a pose to the upright one at the same δ. For δ = 0 this is the motion of the proof of
// §6.3 (Fig. 6.8): slide the midpoint of AB to Φ's centre, then turn AB upright about it (both
// keep A in Φ_L and B in Φ_R). When one part is small (|δ| >= 1/2) the foot in it is held at
// its body position while AB turns upright about it, then AB slides upright (a translation of
// both feet inside their convex parts).
std::vector<BodyPose> to_upright(const PhiParams& params, const FootPair& feet, const BodyPose& x, int k) {
  const double l = feet.length();
  const BodyPose up = upright(params, feet, x.delta);
  const double phi0 = std::atan2(x.pa.y - x.pb.y, x.pa.x - x.pb.x);
  std::vector<BodyPose> poses{x};
  auto turned = [&](Vec2 pivot, double lambda, double phi) {
    Vec2 d{std::cos(phi), std::sin(phi)};
    return BodyPose{pivot + (lambda * l) * d, pivot - ((1 - lambda) * l) * d, x.delta};
  };
  if (std::abs(x.delta) < 0.5) {
    Vec2 mid = 0.5 * (x.pa + x.pb), target = 0.5 * (up.pa + up.pb);
    for (int i = 1; i <= k; ++i) poses.push_back(turned(lerp(mid, target, double(i) / k), 0.5, phi0));
    for (int i = 1; i <= k; ++i) poses.push_back(turned(target, 0.5, lerp(phi0, M_PI / 2, double(i) / k)));
  } else {
    bool hold_a = x.delta > 0;  // Φ_L is the small part
    Vec2 pivot = hold_a ? x.pa : x.pb;
    for (int i = 1; i <= k; ++i) poses.push_back(turned(pivot, hold_a ? 0.0 : 1.0, lerp(phi0, M_PI / 2, double(i) / k)));
    BodyPose v = poses.back();
    for (int i = 1; i <= k; ++i) {
      double s = double(i) / k;
      poses.push_back({lerp(v.pa, up.pa, s), lerp(v.pb, up.pb, s), x.delta});
    }
  }
  return poses;
}

std::vector<PhiConfig> transition(const PhiParams& params, const FootPair& feet, const PhiConfig& from,
                                  const PhiConfig& to, int k) {
  auto there = to_upright(params, feet, body_pose(feet, from), k);
  auto back = to_upright(params, feet, body_pose(feet, to), k);
  std::vector<BodyPose> poses = there;
  // δ moves in steps proportional to the smaller homothety ratio 1 - |δ|: near δ = ±1 the
  // small part changes by a bounded factor per step, as the certificate needs.
  const double sign = to.delta >= from.delta ? 1 : -1;
  for (double d = from.delta;;) {
    double step = (2.0 / k) * std::max(1 - std::abs(d), 1.0 / k);
    d += sign * step;
    if (sign * (to.delta - d) <= 0) break;
    poses.push_back(upright(params, feet, d));
  }
  poses.insert(poses.end(), back.rbegin(), back.rend());
  std::vector<PhiConfig> configs;
  for (const auto& p : poses) configs.push_back(world_config(feet, p));
  return configs;
}

}  // namespace

std::optional<PhiConfig> homothety_witness(const SteppingModel& model, const Stance& a, const Stance& b) {
  bool left_support = same_pose(a.left, b.left);
  const FootPose& support = left_support ? a.left : a.right;
  Part support_part = left_support ? Part::left : Part::right;
  Part swing_part = left_support ? Part::right : Part::left;
  Vec2 from = left_support ? a.right.p : a.left.p, to = left_support ? b.right.p : b.left.p;
  const double r = model.params.r_d(), h = model.params.h_d();
  Vec2 n{-std::sin(support.theta), std::cos(support.theta)};
  // Among δ = ±(1 - 2^-e), the first configuration (largest ε) holding the three feet with a
  // margin (depth in the parts' normalized frame) of r/100, else the one of largest margin, so
  // that the Φ path built on it can be certified.
  // e >= 6 keeps the support's part small enough (1/64 of its size at δ = 0) for the motion of
  // steps_to_phi_path that turns AB about the foot in it: with the feet 3% of r inside the
  // open regions, the turned segment stays in the large part.
  std::optional<PhiConfig> best;
  double best_margin = 0;
  for (int e = 6; e <= 30; ++e) {
    double eps = std::ldexp(1.0, -e);
    double delta = left_support ? 1 - eps : -(1 - eps);
    // The support's part has depth range [eps h/2, eps r/2] along ±n from c: put the foot in its middle.
    Vec2 c = support.p - (left_support ? 1.0 : -1.0) * (eps * (h + r) / 4) * n;
    PhiConfig config{c, support.theta, delta};
    auto normalized = [&](Part part, Vec2 p) {
      return part_depth(model.params, config, part, p) / (part == Part::left ? 1 - delta : 1 + delta);
    };
    double margin = std::min({normalized(support_part, support.p), normalized(swing_part, from), normalized(swing_part, to)});
    if (margin <= best_margin) continue;
    if (in_part(model.params, config, support_part, support.p) && in_part(model.params, config, swing_part, from) &&
        in_part(model.params, config, swing_part, to)) {
      best = config;
      best_margin = margin;
      // Enough room: stop at the largest such ε (the smaller ε, the finer the path must be).
      if (margin >= 0.01 * r) break;
    }
  }
  return best;
}

ToPathResult steps_to_phi_path(const Environment& env, const SteppingModel& model, const StepPlan& plan,
                               const ToPathOptions& options) {
  ToPathResult result;
  const size_t m = plan.stances.size() - 1;
  if (m == 0) {
    result.failure = "a plan of zero steps has no configuration of Φ";
    return result;
  }
  std::vector<PhiConfig> configs;
  for (size_t k = 1; k <= m; ++k) {
    if (!model.interior) {
      configs.push_back(plan.witnesses[k - 1]);
      continue;
    }
    auto w = homothety_witness(model, plan.stances[k - 1], plan.stances[k]);
    if (!w) {
      result.failure = "no configuration of Φ with δ holds the feet of step " + std::to_string(k);
      return result;
    }
    configs.push_back(*w);
  }
  for (int k = options.samples_per_phase; k <= 512; k *= 2) {
    PhiPath path;
    path.configs.push_back(configs.front());
    for (size_t s = 0; s + 1 < configs.size(); ++s) {
      // The stance between step s+1 and step s+2 is held by both configurations.
      const Stance& shared = plan.stances[s + 1];
      FootPair feet{shared.left.p, shared.right.p};
      auto piece = transition(model.params, feet, configs[s], configs[s + 1], k);
      for (size_t i = 1; i < piece.size(); ++i) {
        PhiConfig c = piece[i];
        c.theta = unwrap_near(c.theta, path.configs.back().theta);
        path.configs.push_back(c);
        path.witnesses.push_back({feet.a, feet.b});
      }
    }
    if (configs.size() == 1) {
      // A single step: the path is the one configuration, held still.
      path.configs.push_back(configs.front());
      path.witnesses.push_back({plan.stances[1].left.p, plan.stances[1].right.p});
    }
    result.failure = check_phi_path(env, model.params, path);
    result.path = std::move(path);
    if (result.failure.empty()) return result;
  }
  return result;
}

std::optional<Vec2> free_foot_in_both(const Environment& env, const PhiParams& params, const PhiConfig& a,
                                      const PhiConfig& b, Part part, bool whole_segment) {
  const double scale = part == Part::left ? 1 - b.delta : 1 + b.delta;
  const double r = scale * params.r_d() / 2, h = scale * params.h_d() / 2;
  const double side = part == Part::left ? 1 : -1;
  std::vector<std::pair<double, Vec2>> candidates;
  const int nx = 11, ny = 7;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      Vec2 body{-r + 2 * r * (i + 0.5) / nx, side * (h + (r - h) * (j + 0.5) / ny)};
      Vec2 p = b.c + rotate(body, b.theta);
      double depth = std::min(part_depth(params, a, part, p), part_depth(params, b, part, p));
      if (depth <= 0 || (whole_segment && !witness_holds(params, a, b, part, p))) continue;
      candidates.push_back({depth, p});
    }
  std::sort(candidates.begin(), candidates.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  Rational r2 = params.foot_diameter * params.foot_diameter / 4;
  for (const auto& [depth, p] : candidates)
    if (in_part(params, a, part, p) && in_part(params, b, part, p) && disk_free(env, exact(p), r2)) return p;
  return std::nullopt;
}

CertifyResult certify_phi_path(const Environment& env, const PhiParams& params, std::vector<PhiConfig> configs,
                               int max_refinements) {
  CertifyResult result;
  if (configs.size() < 2) configs.push_back(configs.front());
  result.path.configs.push_back(configs.front());
  // Depth-first over segments, halving a segment while no witness pair is deep enough.
  std::vector<std::pair<PhiConfig, int>> stack;
  for (size_t k = configs.size() - 1; k >= 1; --k) stack.push_back({configs[k], 0});
  while (!stack.empty()) {
    auto [next, level] = stack.back();
    const PhiConfig cur = result.path.configs.back();
    auto l = free_foot_in_both(env, params, cur, next, Part::left, true);
    auto r = free_foot_in_both(env, params, cur, next, Part::right, true);
    if (l && r) {
      result.path.configs.push_back(next);
      result.path.witnesses.push_back({*l, *r});
      stack.pop_back();
      continue;
    }
    if (level >= max_refinements) {
      result.failure = "no witness feet for the segment starting at (" + std::to_string(cur.c.x) + ", " +
                       std::to_string(cur.c.y) + ", θ=" + std::to_string(cur.theta) + ")";
      return result;
    }
    PhiConfig mid{lerp(cur.c, next.c, 0.5), lerp(cur.theta, next.theta, 0.5), lerp(cur.delta, next.delta, 0.5)};
    stack.back().second = level + 1;
    stack.push_back({mid, level + 1});
  }
  result.failure = check_phi_path(env, params, result.path);
  return result;
}

namespace {

// Appends stances turning the feet from their current orientations to (target_left,
// target_right) along the shorter arcs, one foot at a time by at most `max_turn`, the foot that
// lags more first; each step's witness is `witness`.
void turn_feet(StepPlan& plan, const PhiConfig& witness, double target_left, double target_right, double max_turn,
               bool record_witness) {
  Stance s = plan.stances.back();
  target_left = unwrap_near(target_left, s.left.theta);
  target_right = unwrap_near(target_right, s.right.theta);
  double dl = target_left - s.left.theta, dr = target_right - s.right.theta;
  int turns = static_cast<int>(std::ceil(std::max(std::abs(dl), std::abs(dr)) / max_turn));
  double l0 = s.left.theta, r0 = s.right.theta;
  for (int i = 1; i <= turns; ++i) {
    for (bool left : {true, false}) {
      double target = left ? (i == turns ? target_left : l0 + dl * i / turns)
                           : (i == turns ? target_right : r0 + dr * i / turns);
      double& theta = left ? s.left.theta : s.right.theta;
      if (theta == target) continue;
      theta = target;
      plan.stances.push_back(s);
      if (record_witness) plan.witnesses.push_back(witness);
    }
  }
}

void move_foot(StepPlan& plan, const PhiConfig& witness, bool left, Vec2 to, bool record_witness) {
  Stance s = plan.stances.back();
  FootPose& foot = left ? s.left : s.right;
  if (foot.p.x == to.x && foot.p.y == to.y) return;
  foot.p = to;
  plan.stances.push_back(s);
  if (record_witness) plan.witnesses.push_back(witness);
}

}  // namespace

ToStepsResult phi_path_to_steps(const Environment& env, const SteppingModel& model, const PhiPath& path,
                                const Stance& start, const Stance& goal, const ToStepsOptions& options) {
  ToStepsResult result;
  const PhiParams& params = model.params;
  const double max_motion = options.max_motion > 0 ? options.max_motion : params.r_d() / 16;
  // Resample: consecutive configurations move Φ by at most max_motion.
  std::vector<PhiConfig> u{path.configs.front()};
  for (size_t k = 0; k + 1 < path.configs.size(); ++k) {
    const auto &a = path.configs[k], &b = path.configs[k + 1];
    int pieces = std::max(1, static_cast<int>(std::ceil(motion_bound(params, a, b) / max_motion)));
    for (int i = 1; i <= pieces; ++i) {
      double s = double(i) / pieces;
      u.push_back({lerp(a.c, b.c, s), lerp(a.theta, b.theta, s), lerp(a.delta, b.delta, s)});
    }
  }
  // Free feet in the overlaps of consecutive configurations (refining where there is none).
  std::vector<PhiConfig> configs{u.front()};
  std::vector<std::pair<Vec2, Vec2>> feet{{start.left.p, start.right.p}};
  for (size_t k = 1; k < u.size(); ++k) {
    std::vector<std::pair<PhiConfig, int>> stack{{u[k], 0}};
    while (!stack.empty()) {
      auto [next, level] = stack.back();
      const PhiConfig cur = configs.back();
      auto l = free_foot_in_both(env, params, cur, next, Part::left);
      auto r = free_foot_in_both(env, params, cur, next, Part::right);
      if (l && r) {
        configs.push_back(next);
        feet.push_back({*l, *r});
        stack.pop_back();
        continue;
      }
      if (level >= options.max_refinements) {
        result.failure = "no free feet in the overlap of two consecutive configurations of Φ near (" +
                         std::to_string(cur.c.x) + ", " + std::to_string(cur.c.y) + ")";
        return result;
      }
      stack.back().second = level + 1;
      stack.push_back({{lerp(cur.c, next.c, 0.5), lerp(cur.theta, next.theta, 0.5), lerp(cur.delta, next.delta, 0.5)},
                       level + 1});
    }
  }
  feet.push_back({goal.left.p, goal.right.p});
  result.samples = configs.size();
  // Lemma 6.4.1 at every configuration: turn both feet to Φ's orientation (first the right foot
  // to the left foot's, then both together in small turns), then move the left foot and the
  // right foot to the next pair.
  const bool witnessed = !model.interior;
  StepPlan& plan = result.plan;
  plan.stances.push_back(start);
  for (size_t i = 0; i < configs.size(); ++i) {
    const PhiConfig& w = configs[i];
    Stance s = plan.stances.back();
    turn_feet(plan, w, s.left.theta, s.left.theta, 1e9, witnessed);
    turn_feet(plan, w, w.theta, w.theta, options.max_turn, witnessed);
    move_foot(plan, w, true, feet[i + 1].first, witnessed);
    move_foot(plan, w, false, feet[i + 1].second, witnessed);
  }
  turn_feet(plan, configs.back(), goal.left.theta, goal.right.theta, options.max_turn, witnessed);
  // The goal's orientations were reached modulo 2π: state them as given.
  Stance& last = plan.stances.back();
  if (std::abs(last.left.theta - goal.left.theta) < 1e-9 * (1 + std::abs(goal.left.theta)) ||
      std::abs(std::remainder(last.left.theta - goal.left.theta, 2 * M_PI)) < 1e-12)
    last.left.theta = goal.left.theta;
  if (std::abs(std::remainder(last.right.theta - goal.right.theta, 2 * M_PI)) < 1e-12)
    last.right.theta = goal.right.theta;
  result.failure = check_step_plan(env, model, plan);
  return result;
}

}  // namespace footlab::geometry
