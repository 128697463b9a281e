#include "planners/wpg/half_step.hpp"

#include <algorithm>
#include <cmath>

#include "support/error.hpp"

namespace footlab::planners::wpg {

Placement compose(const Placement& f, const Placement& l) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw);
  return {f.x + c * l.x - s * l.y, f.y + s * l.x + c * l.y, f.yaw + l.yaw};
}

Placement relative(const Placement& f, const Placement& w) {
  const double c = std::cos(f.yaw), s = std::sin(f.yaw), dx = w.x - f.x, dy = w.y - f.y;
  return {c * dx + s * dy, -s * dx + c * dy, w.yaw - f.yaw};
}

State& State::operator+=(const State& o) {
  com += o.com, com_velocity += o.com_velocity, com_acceleration += o.com_acceleration;
  zmp += o.zmp, waist_yaw += o.waist_yaw, waist_z += o.waist_z;
  for (int i = 0; i < 2; ++i) foot[i] += o.foot[i], foot_velocity[i] += o.foot_velocity[i];
  return *this;
}
State& State::operator-=(const State& o) {
  com -= o.com, com_velocity -= o.com_velocity, com_acceleration -= o.com_acceleration;
  zmp -= o.zmp, waist_yaw -= o.waist_yaw, waist_z -= o.waist_z;
  for (int i = 0; i < 2; ++i) foot[i] -= o.foot[i], foot_velocity[i] -= o.foot_velocity[i];
  return *this;
}
State State::values_only() const {
  State s = *this;
  s.com_velocity.setZero(), s.com_acceleration.setZero();
  s.foot_velocity[0].setZero(), s.foot_velocity[1].setZero();
  return s;
}

const char* to_string(HalfStepKind kind) { return kind == HalfStepKind::upward ? "upward" : "downward"; }

namespace {

ComAxis solve_axis(const Pendulum& p, const CubicShift& z, double T, BoundarySolve solve) {
  switch (solve) {
    case BoundarySolve::closed_form: return ComAxis::closed_form(p, z, T);
    case BoundarySolve::dichotomy: return ComAxis::dichotomy(p, z, T);
    case BoundarySolve::at_rest: break;
  }
  return ComAxis::at_rest(p, z, T);
}

// ZMP and CoM go from the midpoint of the feet to the support foot's centre (upward, eqs.
// 4.11-4.14) or back (downward).
CubicShift zmp_shift(HalfStepKind kind, double mid, const robot::GaitParameters& G) {
  return kind == HalfStepKind::upward ? CubicShift{mid, 0, G.t1, G.t2()}
                                      : CubicShift{0, mid, G.t1, G.t2()};
}

}  // namespace

namespace {
HalfStepShape resolved(const robot::Robot& robot, HalfStepShape shape) {
  if (shape.via_z <= 0) shape.via_z = robot.gait.via_z;
  ensure(shape.via_z > robot.gait.h_clear, "HalfStep: the via-point height must exceed h_clear");
  ensure(shape.waist_drop >= 0 && shape.waist_drop < robot.gait.z_c, "HalfStep: waist drop outside [0, z_c)");
  return shape;
}
}  // namespace

HalfStep::HalfStep(const robot::Robot& robot, HalfStepKind kind, Side support, Placement support_pose,
                   Placement ground, BoundarySolve solve, HalfStepShape shape)
    : kind_(kind),
      support_(support),
      support_pose_(support_pose),
      ground_(ground),
      shape_(resolved(robot, shape)),
      T_(robot.gait.T),
      com_x_(solve_axis({robot.gait.z_c - shape_.waist_drop, robot.gait.g}, zmp_shift(kind, ground.x / 2, robot.gait),
                        T_, solve)),
      com_y_(solve_axis({robot.gait.z_c - shape_.waist_drop, robot.gait.g}, zmp_shift(kind, ground.y / 2, robot.gait),
                        T_, solve)) {
  const robot::GaitParameters& G = robot.gait;
  const double via_z = shape_.via_z, low = G.waist_height - shape_.waist_drop;
  cos_yaw_ = std::cos(support_pose.yaw);
  sin_yaw_ = std::sin(support_pose.yaw);
  const double via_y = robot::lateral_sign(robot::other(support)) * G.via_y;
  // The swing foot moves only while the other foot is the only support, after the ZMP shift
  // of an upward half-step ([t2, T]) and before that of a downward one ([0, t1]): the ZMP is
  // then at the support foot's centre. It rises to via_z over the first share rise_fraction of
  // the swing (upward; downward it comes down over the last share). It leaves and lands
  // vertically (§4.2.1): its horizontal motion and turn wait until it is h_clear high (and at
  // least a share lift_fraction of the swing), and end when it comes back down to h_clear (F's
  // symmetry B(u) + B(1 - u) = 1).
  const double swing = kind == HalfStepKind::upward ? T_ - G.t2() : G.t1, rise = G.rise_fraction * swing;
  const double lift = std::max(swing * G.lift_fraction, rise * inverse_smooth_profile(G.h_clear / via_z));
  // The waist comes down over the downward swing and back up over the upward one, while the CoM
  // rests horizontally above the support foot (ẍ = 0, so the ZMP is x whatever z does), and
  // stays low through both ZMP shifts between them, where the pendulum is z_c - waist_drop high.
  if (kind == HalfStepKind::upward) {
    waist_z_ = {low, G.waist_height, G.t2(), T_};
    swing_z_ = {0, via_z, G.t2(), G.t2() + rise};
    swing_x_ = {ground.x, 0, G.t2() + lift, T_};  // (4.24)
    swing_y_ = {ground.y, via_y, G.t2() + lift, T_};  // (4.25)
    swing_yaw_ = {ground.yaw, 0, G.t2() + lift, T_};  // (4.26)
  } else {
    waist_z_ = {G.waist_height, low, 0, G.t1};
    swing_z_ = {via_z, 0, G.t1 - rise, G.t1};
    swing_x_ = {0, ground.x, 0, G.t1 - lift};
    swing_y_ = {via_y, ground.y, 0, G.t1 - lift};
    swing_yaw_ = {0, ground.yaw, 0, G.t1 - lift};
  }
  swing_shares_span_ = swing_y_.same_span(swing_x_) && swing_yaw_.same_span(swing_x_);
}

State HalfStep::at(double t) const {
  State st;
  at(t, st);
  return st;
}

void HalfStep::at(double t, State& st) const {
  const double c = cos_yaw_, s = sin_yaw_;
  auto rotate = [&](double x, double y) { return Eigen::Vector2d(c * x - s * y, s * x + c * y); };
  const Eigen::Vector2d origin(support_pose_.x, support_pose_.y);
  // Both axes share w and the phase times (§4.2.1): one exp (at rest one septic S, for the CoM
  // and the ZMP) for the two (4.4).
  const ComAxis::Basis bx = com_x_.basis(t), by = com_y_.same_phases(com_x_) ? bx : com_y_.basis(t);
  const Jet cx = com_x_.com(t, bx), cy = com_y_.com(t, by), px = com_x_.zmp(t, bx), py = com_y_.zmp(t, by);
  st.com = origin + rotate(cx.v, cy.v);
  st.com_velocity = rotate(cx.d, cy.d);
  st.com_acceleration = rotate(cx.dd, cy.dd);
  st.zmp = origin + rotate(px.v, py.v);
  st.waist_z = waist_z_.at(t).v;
  // The swing foot's x, y and yaw ramps share their span: one B for the three.
  Jet fx, fy, fyaw;
  if (swing_shares_span_) {
    const Jet b = t > swing_x_.t_begin && t < swing_x_.t_end ? swing_x_.profile(t) : Jet{};
    fx = swing_x_.at(t, b), fy = swing_y_.at(t, b), fyaw = swing_yaw_.at(t, b);
  } else {
    fx = swing_x_.at(t), fy = swing_y_.at(t), fyaw = swing_yaw_.at(t);
  }
  const Jet fz = swing_z_.at(t);
  const int sw = static_cast<int>(robot::other(support_)), su = static_cast<int>(support_);
  const Eigen::Vector2d p = origin + rotate(fx.v, fy.v), v = rotate(fx.d, fy.d);
  st.foot[sw] << p.x(), p.y(), fz.v, support_pose_.yaw + fyaw.v;
  // §4.3.1's convention: the waist's yaw is the mean of the feet's, so it turns with the swing
  // foot by half its turn (with (4.15)'s support orientation the support hip's yaw took the whole
  // 30° of a turn, on its limit; docs/wpg.md "Transition model").
  st.waist_yaw = support_pose_.yaw + fyaw.v / 2;
  st.foot_velocity[sw] << v.x(), v.y(), fz.d, fyaw.d;
  st.foot[su] << support_pose_.x, support_pose_.y, 0, support_pose_.yaw;
  st.foot_velocity[su].setZero();
}

[[gnu::target_clones("avx2", "default")]] void HalfStep::at_each(const double* t, int m, StateBlock& out) const {
  if (m > StateBlock::kSize) throw InternalError("HalfStep::at_each: too many samples");
  constexpr int K = StateBlock::kSize;
  // The CoM and ZMP in the support foot's frame (as at(t)).
  alignas(64) double cxv[K], cxd[K], cxdd[K], pxv[K], cyv[K], cyd[K], cydd[K], pyv[K];
  if (com_x_.is_at_rest() && com_y_.is_at_rest()) {
    com_x_.rest_at_each(t, m, cxv, cxd, cxdd, pxv);
    com_y_.rest_at_each(t, m, cyv, cyd, cydd, pyv);
  } else {
    for (int i = 0; i < m; ++i) {
      const ComAxis::Basis bx = com_x_.basis(t[i]), by = com_y_.same_phases(com_x_) ? bx : com_y_.basis(t[i]);
      const Jet cx = com_x_.com(t[i], bx), cy = com_y_.com(t[i], by);
      cxv[i] = cx.v, cxd[i] = cx.d, cxdd[i] = cx.dd, pxv[i] = com_x_.zmp(t[i], bx).v;
      cyv[i] = cy.v, cyd[i] = cy.d, cydd[i] = cy.dd, pyv[i] = com_y_.zmp(t[i], by).v;
    }
  }
  const double c = cos_yaw_, s = sin_yaw_, ox = support_pose_.x, oy = support_pose_.y, yaw = support_pose_.yaw;
  // origin + rotate(x, y), rotate(x, y) = (c x - s y, s x + c y), field by field.
  auto rotate_into = [&](const double* x, const double* y, double ox_, double oy_, int fx, int fy) {
    double *u = out.f[fx], *w = out.f[fy];
    for (int i = 0; i < m; ++i) u[i] = ox_ + (c * x[i] - s * y[i]), w[i] = oy_ + (s * x[i] + c * y[i]);
  };
  auto rotate_vector_into = [&](const double* x, const double* y, int fx, int fy) {
    double *u = out.f[fx], *w = out.f[fy];
    for (int i = 0; i < m; ++i) u[i] = c * x[i] - s * y[i], w[i] = s * x[i] + c * y[i];
  };
  rotate_into(cxv, cyv, ox, oy, field::com_x, field::com_y);
  rotate_vector_into(cxd, cyd, field::com_vx, field::com_vy);
  rotate_vector_into(cxdd, cydd, field::com_ax, field::com_ay);
  rotate_into(pxv, pyv, ox, oy, field::zmp_x, field::zmp_y);
  // The swing foot's ramps (the x, y and yaw ramps share one B per sample when they share their
  // span); cxd, cxdd, ... are reused as scratch.
  double *rv = cxv, *rd = cxd, *pv = cxdd, *pd = pxv;
  waist_z_.at_each(t, m, out.f[field::waist_z], rd);
  const int sw = static_cast<int>(robot::other(support_)), su = static_cast<int>(support_);
  const int foot = field::foot + 4 * sw, velocity = field::foot_velocity + 4 * sw;
  double *xv = cyv, *xd = cyd, *yv = cydd, *yd = pyv;
  if (swing_shares_span_) {
    swing_x_.at_each(t, m, xv, xd, pv, pd);
    swing_y_.at_each_from_profile(t, m, pv, pd, yv, yd);
    swing_yaw_.at_each_from_profile(t, m, pv, pd, rv, rd);
  } else {
    swing_x_.at_each(t, m, xv, xd);
    swing_y_.at_each(t, m, yv, yd);
    swing_yaw_.at_each(t, m, rv, rd);
  }
  rotate_into(xv, yv, ox, oy, foot, foot + 1);
  rotate_vector_into(xd, yd, velocity, velocity + 1);
  for (int i = 0; i < m; ++i)
    out.f[foot + 3][i] = yaw + rv[i], out.f[velocity + 3][i] = rd[i], out.f[field::waist_yaw][i] = yaw + rv[i] / 2;
  swing_z_.at_each(t, m, out.f[foot + 2], out.f[velocity + 2]);
  const int support_foot = field::foot + 4 * su, support_velocity = field::foot_velocity + 4 * su;
  const double support[4] = {support_pose_.x, support_pose_.y, 0, yaw};
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < m; ++i) out.f[support_foot + j][i] = support[j], out.f[support_velocity + j][i] = 0;
}

}  // namespace footlab::planners::wpg
