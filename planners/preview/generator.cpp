#include "planners/preview/generator.hpp"

#include <cmath>

#include "planners/wpg/profile.hpp"

namespace footlab::planners::preview {

PreviewGenerator::PreviewGenerator(const robot::Robot& robot, PreviewParameters parameters)
    : robot_(robot),
      parameters_(parameters),
      controller_({robot.gait.z_c, robot.gait.g, parameters.dt}, parameters.weights) {}

namespace {

// The swing foot over a single-support phase: it rises and comes down (two C^2 ramps meeting
// at the apex with zero speed) and moves horizontally only inside [begin + lift, end - lift],
// while it is in the air.
void swing_foot(const Phase& p, double lift_fraction, double height, double t, Eigen::Vector4d& f,
                Eigen::Vector4d& v) {
  const double mid = 0.5 * (p.begin + p.end), lift = lift_fraction * (p.end - p.begin);
  const wpg::Jet z = t <= mid ? wpg::SmoothRamp(0, height, p.begin, mid).at(t) : wpg::SmoothRamp(height, 0, mid, p.end).at(t);
  const double b = p.begin + lift, e = p.end - lift;
  const wpg::Jet x = wpg::SmoothRamp(p.swing_from.x, p.swing_to.x, b, e).at(t);
  const wpg::Jet y = wpg::SmoothRamp(p.swing_from.y, p.swing_to.y, b, e).at(t);
  const wpg::Jet yaw = wpg::SmoothRamp(p.swing_from.yaw, p.swing_to.yaw, b, e).at(t);
  f << x.v, y.v, z.v, yaw.v;
  v << x.d, y.d, z.d, yaw.d;
}

}  // namespace

PreviewWalk PreviewGenerator::generate(const FootstepPlan& plan, bool with_ik) const {
  PreviewWalk w;
  w.timeline = make_timeline(plan, parameters_.timing);
  const double dt = parameters_.dt;
  const std::size_t n = static_cast<std::size_t>(std::floor(w.timeline.duration() / dt + 1e-9)) + 1;
  std::vector<double> rx(n), ry(n);
  w.zmp_reference.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    w.zmp_reference[k] = w.timeline.zmp_reference(static_cast<double>(k) * dt);
    rx[k] = w.zmp_reference[k].x(), ry[k] = w.zmp_reference[k].y();
  }
  const AxisTrajectory cx = controller_.track(rx), cy = controller_.track(ry);
  w.samples.resize(n);
  const Timing& T = parameters_.timing;
  for (std::size_t k = 0; k < n; ++k) {
    wpg::Sample& s = w.samples[k];
    s.t = static_cast<double>(k) * dt;
    wpg::State& st = s.state;
    st.com = {cx.c[k], cy.c[k]};
    st.com_velocity = {cx.cd[k], cy.cd[k]};
    st.com_acceleration = {cx.cdd[k], cy.cdd[k]};
    st.zmp = {cx.p[k], cy.p[k]};
    st.waist_z = robot_.gait.waist_height;  // the cart-table model's constant height
    const Phase& p = w.timeline.at(s.t);
    const int su = static_cast<int>(p.support), sw = static_cast<int>(robot::other(p.support));
    st.foot[su] << p.support_pose.x, p.support_pose.y, 0, p.support_pose.yaw;
    st.foot_velocity[su].setZero();
    if (p.single_support) {
      swing_foot(p, T.lift_fraction, T.step_height, s.t, st.foot[sw], st.foot_velocity[sw]);
      st.waist_yaw = wpg::SmoothRamp(p.waist_from, p.waist_to, p.begin, p.end).at(s.t).v;
    } else {
      st.foot[sw] << p.swing_from.x, p.swing_from.y, 0, p.swing_from.yaw;
      st.foot_velocity[sw].setZero();
      st.waist_yaw = p.waist_from;
    }
  }
  if (with_ik) {
    wpg::solve_ik(robot_, w.samples);
    for (const wpg::Sample& s : w.samples) w.all_reachable = w.all_reachable && s.reachable;
  }
  return w;
}

std::vector<wpg::Sample> with_reference_zmp(const PreviewWalk& walk) {
  std::vector<wpg::Sample> s = walk.samples;
  for (std::size_t k = 0; k < s.size(); ++k) s[k].state.zmp = walk.zmp_reference[k];
  return s;
}

}  // namespace footlab::planners::preview
