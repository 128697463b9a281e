#include "planners/continuous/box_sizing.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <optional>

#include "planners/robot/body.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/sequence.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"

namespace footlab::planners::continuous {

using geometry::FootPose;
using geometry::Part;
using geometry::Stance;
using robot::Side;
using geometry::Vec2;

namespace {
Vec2 uniform_in_part(const ContinuousModel& m, const geometry::PhiConfig& c, Part part, support::Rng& rng) {
  const double scale = part == Part::left ? 1 - c.delta : 1 + c.delta, r2 = scale * m.phi.r / 2;
  for (;;) {
    const Vec2 p{rng.uniform(-r2, r2), rng.uniform(-r2, r2)};
    if (part_depth(m.phi, c, part, p) >= 0) return p;
  }
}
}  // namespace

namespace {
// The interior test of an E set (geometry/phi.cpp's in_E_R for side = 1, in_E_L for side = -1)
// in doubles, on the same cos/sin doubles that the exact test converts to rationals: the lateral
// offset and r² - |q - a|² err by less than 1e-13 for coordinates of a room, so beyond 1e-9 of
// a boundary the sign is the exact one. nullopt nearer a boundary: left to GMP.
std::optional<bool> interior_of_E(const FootPose& from, Vec2 q, double side, double r, double h) {
  const double ux = std::cos(from.theta), uy = std::sin(from.theta), dx = q.x - from.p.x, dy = q.y - from.p.y;
  const double lateral = side * (uy * dx - ux * dy) - h * std::hypot(ux, uy), reach = r * r - (dx * dx + dy * dy);
  constexpr double kUndecided = 1e-9;
  if (lateral < -kUndecided || reach < -kUndecided) return false;
  if (lateral > kUndecided && reach > kUndecided) return true;
  return std::nullopt;
}
}  // namespace

bool stance_admitted(const ContinuousModel& model, const Stance& stance) {
  // A floating-point filter first (Algorithm 4 tests hundreds of candidate stances per step);
  // the answer is always the exact one.
  const std::optional<bool> right = interior_of_E(stance.left, stance.right.p, 1, model.phi.r, model.phi.h);
  const std::optional<bool> left = interior_of_E(stance.right, stance.left.p, -1, model.phi.r, model.phi.h);
  if ((right && !*right) || (left && !*left)) return false;
  if (right && left) return true;
  geometry::SteppingModel sm;
  sm.params = model.phi.params();
  sm.interior = true;
  return geometry::stance_acceptable(sm, stance);
}

AdmittedPair sample_admitted_pair(const ContinuousModel& m, std::uint64_t seed) {
  support::Rng rng(seed);
  for (;;) {
    AdmittedPair a;
    a.config.delta = rng.uniform(-m.phi.delta_max, m.phi.delta_max);
    a.left = {uniform_in_part(m, a.config, Part::left, rng), rng.uniform(-m.phi.yaw_tolerance, m.phi.yaw_tolerance)};
    a.right = {uniform_in_part(m, a.config, Part::right, rng), rng.uniform(-m.phi.yaw_tolerance, m.phi.yaw_tolerance)};
    if (stance_admitted(m, {a.left, a.right})) return a;
  }
}

wpg::Placement relative_placement(const FootPose& s, const FootPose& o) {
  wpg::Placement p = wpg::relative({s.p.x, s.p.y, s.theta}, {o.p.x, o.p.y, o.theta});
  // Poses along a path carry unwrapped yaws (θ may pass ±π): the step turns by the shorter way.
  p.yaw = std::remainder(p.yaw, 2 * M_PI);
  return p;
}

namespace {
struct Extent {
  double xmin = 1e9, xmax = -1e9, ymax = 0;
  void add(double x, double y, double pad) {
    xmin = std::min(xmin, x - pad), xmax = std::max(xmax, x + pad), ymax = std::max(ymax, std::abs(y) + pad);
  }
  void merge(const Extent& o) { xmin = std::min(xmin, o.xmin), xmax = std::max(xmax, o.xmax), ymax = std::max(ymax, o.ymax); }
};

// A shape's points (with a padding radius) in the world, from the link's pose.
struct ShapePoint {
  Eigen::Vector3d p;
  double radius;
};
void shape_points(const robot::Robot& robot, const robot::BodyFrames& f, int link, std::vector<ShapePoint>& out) {
  const robot::Pose& P = f.link[link];
  auto box = [&](const robot::Box& b) {
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
      out.push_back({P.apply(b.centre + s.cwiseProduct(b.size)), 0});
    }
  };
  auto capsule = [&](const robot::Capsule& c) {
    for (int i = 0; i <= 16; ++i) out.push_back({P.apply({0, 0, -(c.from + (c.to - c.from) * i / 16.0)}), c.radius});
  };
  if (link == robot::waist) box(robot.waist_box);
  else if (link == robot::right_foot || link == robot::left_foot) box(robot.foot_box);
  else if (link == robot::right_thigh || link == robot::left_thigh) capsule(robot.thigh_capsule);
  else capsule(robot.shin_capsule);
}

int leg_link(Side side, int j) { return (side == Side::left ? robot::left_thigh : robot::right_thigh) + j; }

struct PairExtents {
  Extent lower, upper;
  std::size_t samples = 0, unreachable = 0;
};

// One transition around the double support (S, O): support S at the walk's origin.
void measure_transition(const robot::Robot& raw, const ContinuousModel& m, const FootPose& S, Side s_side,
                        const FootPose& O, PairExtents& e) {
  const wpg::Placement rel = relative_placement(S, O);
  const wpg::Sequence seq = wpg::make_walk(raw, s_side, {rel});
  const std::vector<wpg::Sample> samples = wpg::sample(raw, seq, raw.gait.sample_dt);
  const Side o_side = robot::other(s_side);
  std::vector<ShapePoint> pts;
  for (const wpg::Sample& smp : samples) {
    ++e.samples;
    if (!smp.reachable) {
      ++e.unreachable;
      continue;
    }
    const robot::BodyFrames f = robot::body_frames(raw, wpg::waist_pose(raw, smp.state), smp.q);
    for (Side side : {s_side, o_side}) {
      // The placement this leg is nearest to (walk frame): S at the origin, O at rel.
      const Eigen::Vector4d& foot = smp.state.foot[static_cast<int>(side)];
      const wpg::Placement place = side == s_side ? wpg::Placement{} : rel;
      for (int j = 0; j < 3; ++j) {
        pts.clear();
        shape_points(raw, f, leg_link(side, j), pts);
        for (const ShapePoint& q : pts) {
          if (q.p.z() - q.radius < m.h_m && foot.z() < m.h_m) {
            const wpg::Placement local = wpg::relative(place, {q.p.x(), q.p.y(), 0});
            e.lower.add(local.x, local.y, q.radius);
          }
          if (q.p.z() + q.radius > m.h_m) {
            const wpg::Placement phi = wpg::compose({S.p.x, S.p.y, S.theta}, {q.p.x(), q.p.y(), 0});
            e.upper.add(phi.x, phi.y, q.radius);
          }
        }
      }
    }
    pts.clear();
    shape_points(raw, f, robot::waist, pts);
    const robot::Pose w = wpg::waist_pose(raw, smp.state);
    for (int i = 0; i < 4; ++i) {  // the upper-body envelope about the waist
      const Eigen::Vector3d corner((i & 1 ? 0.5 : -0.5) * m.upper_body_length, (i & 2 ? 0.5 : -0.5) * m.upper_body_width, 0);
      pts.push_back({w.apply(corner), 0});
    }
    for (const ShapePoint& q : pts) {
      const wpg::Placement phi = wpg::compose({S.p.x, S.p.y, S.theta}, {q.p.x(), q.p.y(), 0});
      e.upper.add(phi.x, phi.y, q.radius);
    }
  }
}
}  // namespace

support::Json BoxMeasurement::to_json() const {
  return {{"lower_box", {{"length", lower.length}, {"width", lower.width}, {"centre_x", lower.centre_x}}},
          {"upper_box", {{"length", upper.length}, {"width", upper.width}, {"centre_x", upper.centre_x}}},
          {"transitions", transitions},
          {"samples", samples},
          {"unreachable_samples", unreachable_samples}};
}

BoxMeasurement measure_boxes(const robot::Robot& robot, const ContinuousModel& m, std::size_t pairs,
                             std::uint64_t seed, int jobs) {
  const robot::Robot raw = raw_step_robot(robot, m);
  std::vector<PairExtents> per(pairs);
  support::parallel_for(pairs, jobs, [&](std::size_t i) {
    const AdmittedPair a = sample_admitted_pair(m, support::derive_seed(seed, i));
    measure_transition(raw, m, a.left, Side::left, a.right, per[i]);
    measure_transition(raw, m, a.right, Side::right, a.left, per[i]);
  });
  PairExtents all;
  for (const PairExtents& e : per) {
    all.lower.merge(e.lower), all.upper.merge(e.upper);
    all.samples += e.samples, all.unreachable += e.unreachable;
  }
  BoxMeasurement b;
  b.lower = {all.lower.xmax - all.lower.xmin, 2 * all.lower.ymax, (all.lower.xmax + all.lower.xmin) / 2};
  b.upper = {all.upper.xmax - all.upper.xmin, 2 * all.upper.ymax, (all.upper.xmax + all.upper.xmin) / 2, 0};
  b.transitions = 2 * pairs;
  b.samples = all.samples;
  b.unreachable_samples = all.unreachable;
  return b;
}

bool box_holds(const LowerBox& r, const LowerBox& m) {
  return r.centre_x - r.length / 2 <= m.centre_x - m.length / 2 && r.centre_x + r.length / 2 >= m.centre_x + m.length / 2 &&
         r.width >= m.width;
}
bool box_holds(const UpperBox& r, const UpperBox& m) {
  return r.centre_x - r.length / 2 <= m.centre_x - m.length / 2 && r.centre_x + r.length / 2 >= m.centre_x + m.length / 2 &&
         r.width >= m.width;
}

support::Json PairVerification::to_json() const {
  auto step = [](const wpg::Placement& p) { return support::Json{p.x, p.y, p.yaw * 180 / M_PI}; };
  return {{"pairs", pairs},
          {"transitions", transitions},
          {"worst_f_sigma", worst_f_sigma},
          {"worst_step", step(worst_step)},
          {"worst_raw_f_sigma", worst_raw_f_sigma},
          {"worst_raw_step", step(worst_raw_step)},
          {"raw_kinematic", raw_kinematic},
          {"worst_terms", worst_terms},
          {"worst_raw_terms", worst_raw_terms}};
}

PairVerification verify_pairs(const robot::Robot& robot, const ContinuousModel& m, std::size_t pairs,
                              std::uint64_t seed, int jobs, bool progress) {
  const robot::Robot raw = raw_step_robot(robot, m);
  const robot::SelfCollision collision(robot), raw_collision(raw);
  struct One {
    wpg::Feasibility f[2][2];  // [support][standard, raw]
    wpg::Placement step[2];
    bool kinematic = true;
  };
  std::vector<One> out(pairs);
  support::Progress bar("Φ pairs: f_sigma", pairs, progress);
  support::parallel_for(pairs, jobs, [&](std::size_t i) {
    const AdmittedPair a = sample_admitted_pair(m, support::derive_seed(seed, i));
    for (int k = 0; k < 2; ++k) {
      const FootPose& S = k == 0 ? a.left : a.right;
      const FootPose& O = k == 0 ? a.right : a.left;
      const Side side = k == 0 ? Side::left : Side::right;
      const wpg::Placement rel = relative_placement(S, O);
      out[i].step[k] = rel;
      const wpg::Sequence seq = wpg::make_walk(robot, side, {rel});
      out[i].f[k][0] = wpg::evaluate_feasibility(robot, collision, wpg::sample(robot, seq, robot.gait.sample_dt));
      const wpg::Sequence raw_seq = wpg::make_walk(raw, side, {rel});
      const auto raw_samples = wpg::sample(raw, raw_seq, raw.gait.sample_dt);
      out[i].f[k][1] = wpg::evaluate_feasibility(raw, raw_collision, raw_samples);
      out[i].kinematic = out[i].kinematic && wpg::kinematic_summary(raw, raw_collision, raw_samples, true).feasible();
    }
    bar.advance();
  });
  bar.finish();
  PairVerification v;
  v.pairs = pairs;
  v.transitions = 2 * pairs;
  for (const One& o : out)
    for (int k = 0; k < 2; ++k) {
      if (o.f[k][0].f_sigma < v.worst_f_sigma)
        v.worst_f_sigma = o.f[k][0].f_sigma, v.worst_step = o.step[k], v.worst_terms = o.f[k][0].to_json();
      if (o.f[k][1].f_sigma < v.worst_raw_f_sigma)
        v.worst_raw_f_sigma = o.f[k][1].f_sigma, v.worst_raw_step = o.step[k], v.worst_raw_terms = o.f[k][1].to_json();
      v.raw_kinematic = v.raw_kinematic && o.kinematic;
    }
  return v;
}

}  // namespace footlab::planners::continuous
