#include "planners/wpg/sampling.hpp"

#include <bit>
#include <cmath>
#include <cstdint>

namespace footlab::planners::wpg {

robot::Pose waist_pose(const robot::Robot& robot, const State& s) {
  return robot::yaw_pose(s.com.x(), s.com.y(), robot.gait.waist_height, s.waist_yaw);
}

robot::Pose foot_pose(const State& s, Side side) {
  const Eigen::Vector4d& f = s.foot[static_cast<int>(side)];
  return robot::yaw_pose(f[0], f[1], f[2], f[3]);
}

namespace {
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// cos and sin of a yaw of every sample, computed once per run of equal yaws (bit for bit: the
// same polynomial_sincos, vectorised across the runs): run[i] holds sample i's.
struct YawRuns {
  std::vector<robot::YawPose> pose;  // yaw, cos_yaw, sin_yaw of each run
  std::vector<std::uint32_t> run;
};
YawRuns yaw_runs(const double* yaw, std::size_t n) {
  YawRuns r;
  r.run.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (r.pose.empty() || !same_bits(yaw[i], r.pose.back().yaw)) r.pose.emplace_back().yaw = yaw[i];
    r.run[i] = static_cast<std::uint32_t>(r.pose.size() - 1);
  }
  robot::set_cos_sin(r.pose);
  return r;
}

// The joint angles of out[i] from the state in column i of `s`.
void solve_ik(const robot::Robot& robot, const StateColumns& s, std::vector<Sample>& out) {
  // Per leg, the IK runs only on the samples whose input (waist x, y, yaw; that foot's pose)
  // differs from the previous sample's, bit for bit (a leg stands still while only the other
  // foot swings, and both while the CoM rests between two ZMP shifts): the IK is a function of
  // its input, so a repeated input repeats its angles bit for bit. Over those samples: the
  // waist and foot poses, then the IK of all of them at once, vectorised across poses. The
  // waist height is the robot's constant.
  const std::size_t n = out.size();
  const YawRuns waist_yaw = yaw_runs(s[field::waist_yaw], n);
  std::vector<robot::YawPose> waists, feet;
  std::vector<std::optional<robot::LegAngles>> legs;
  waists.reserve(n), feet.reserve(n), legs.reserve(n);
  std::vector<std::uint32_t> solved(n);  // sample i takes legs[solved[i]]
  const double *cx = s[field::com_x], *cy = s[field::com_y], *wyaw = s[field::waist_yaw];
  for (Side side : {Side::right, Side::left}) {
    const int foot = field::foot + 4 * static_cast<int>(side);
    const double *fx = s[foot], *fy = s[foot + 1], *fz = s[foot + 2], *fyaw = s[foot + 3];
    const YawRuns foot_yaw = yaw_runs(fyaw, n);
    waists.clear(), feet.clear();
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t p = i == 0 ? 0 : i - 1;
      const bool same = i > 0 && same_bits(cx[i], cx[p]) && same_bits(cy[i], cy[p]) && same_bits(wyaw[i], wyaw[p]) &&
                        same_bits(fx[i], fx[p]) && same_bits(fy[i], fy[p]) && same_bits(fz[i], fz[p]) &&
                        same_bits(fyaw[i], fyaw[p]);
      if (!same) {
        robot::YawPose w = waist_yaw.pose[waist_yaw.run[i]], f = foot_yaw.pose[foot_yaw.run[i]];
        w.p = {cx[i], cy[i], robot.gait.waist_height};
        f.p = {fx[i], fy[i], fz[i]};
        waists.push_back(w), feet.push_back(f);
      }
      solved[i] = static_cast<std::uint32_t>(waists.size() - 1);
    }
    legs.resize(waists.size());
    robot::flat_leg_ik(robot, side, waists, feet, legs);
    for (std::size_t i = 0; i < n; ++i) {
      const std::optional<robot::LegAngles>& q = legs[solved[i]];
      if (q) robot::set_leg_angles(out[i].q, side, *q);
      else out[i].reachable = false;
    }
  }
}
}  // namespace

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  // t_begin + i dt for i = 0..n, and t_end unless the last of them is already there.
  const double last = t_begin + static_cast<double>(n) * dt;
  std::vector<double> times(t_end - last < 1e-9 * dt ? n + 1 : n + 2);
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = i <= n ? t_begin + static_cast<double>(i) * dt : t_end;
  // The time functions of all samples at once, field by field (Sequence::at over the times).
  StateColumns states;
  seq.at(times, states);
  // Copies of one default Sample (a Sample built in place is zeroed by `rep stos`, slow to start).
  std::vector<Sample> out(times.size(), Sample{});
  for (std::size_t i = 0; i < out.size(); ++i) out[i].t = times[i], states.get(i, out[i].state);
  solve_ik(robot, states, out);
  return out;
}

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  StateColumns states;
  states.resize(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const StateFields x = to_fields(out[i].state);
    for (int f = 0; f < field::count; ++f) states[f][i] = x[f];
  }
  solve_ik(robot, states, out);
}

}  // namespace footlab::planners::wpg
