#include "planners/wpg/sampling.hpp"

#include <array>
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
void yaw_runs(const StateColumns& s, int f, YawRuns& r) {
  r.run.resize(s.n);
  r.pose.clear();
  for (std::size_t i = 0; i < s.n; ++i) {
    const double yaw = s.value(i, f);
    if (r.pose.empty() || !same_bits(yaw, r.pose.back().yaw)) r.pose.emplace_back().yaw = yaw;
    r.run[i] = static_cast<std::uint32_t>(r.pose.size() - 1);
  }
  robot::set_cos_sin(r.pose);
}

// The IK of one leg at every sample of `s`: sample i takes legs[solved[i]].
struct LegSolutions {
  std::vector<std::optional<robot::LegAngles>> legs;
  std::vector<std::uint32_t> solved;
};

// The buffers of one sampling (columns, IK inputs).
struct Scratch {
  std::vector<double> times;
  StateColumns states;
  YawRuns waist_yaw, foot_yaw;
  std::vector<robot::YawPose> waists, feet;
  std::array<LegSolutions, 2> legs;
};

// Into buffers.legs.
const std::array<LegSolutions, 2>& solve_ik(const robot::Robot& robot, const StateColumns& s, Scratch& buffers) {
  // Per leg, the IK runs only on the samples whose input (waist x, y, yaw; that foot's pose)
  // differs from the previous sample's, bit for bit (a leg stands still while only the other
  // foot swings, and both while the CoM rests between two ZMP shifts): the IK is a function of
  // its input, so a repeated input repeats its angles bit for bit. Over those samples: the
  // waist and foot poses, then the IK of all of them at once, vectorised across poses. The
  // waist height is the robot's constant.
  const std::size_t n = s.n;
  const YawRuns& waist_yaw = buffers.waist_yaw;
  yaw_runs(s, field::waist_yaw, buffers.waist_yaw);
  std::vector<robot::YawPose>&waists = buffers.waists, &feet = buffers.feet;
  std::array<LegSolutions, 2>& out = buffers.legs;
  for (Side side : {Side::right, Side::left}) {
    const int foot = field::foot + 4 * static_cast<int>(side);
    const YawRuns& foot_yaw = buffers.foot_yaw;
    yaw_runs(s, foot + 3, buffers.foot_yaw);
    LegSolutions& leg = out[static_cast<int>(side)];
    leg.solved.resize(n);
    waists.clear(), feet.clear();
    constexpr std::size_t K = StateColumns::K;
    for (std::size_t i = 0; i < n; ++i) {
      const double *x = s.sample(i), *p = i == 0 ? x : s.sample(i - 1);
      auto same_field = [&](int f) { return same_bits(x[f * K], p[f * K]); };
      const bool same = i > 0 && same_field(field::com_x) && same_field(field::com_y) && same_field(field::waist_yaw) &&
                        same_field(foot) && same_field(foot + 1) && same_field(foot + 2) && same_field(foot + 3);
      if (!same) {
        robot::YawPose& w = waists.emplace_back(waist_yaw.pose[waist_yaw.run[i]]);
        robot::YawPose& f = feet.emplace_back(foot_yaw.pose[foot_yaw.run[i]]);
        w.p = {x[field::com_x * K], x[field::com_y * K], robot.gait.waist_height};
        f.p = {x[foot * K], x[(foot + 1) * K], x[(foot + 2) * K]};
      }
      leg.solved[i] = static_cast<std::uint32_t>(waists.size() - 1);
    }
    leg.legs.resize(waists.size());
    robot::flat_leg_ik(robot, side, waists, feet, leg.legs);
  }
  return out;
}

// The joint angles of sample i from both legs' solutions (`reachable` cleared if one has none).
void set_angles(const std::array<LegSolutions, 2>& legs, std::size_t i, Sample& out) {
  for (Side side : {Side::right, Side::left}) {
    const LegSolutions& leg = legs[static_cast<int>(side)];
    const std::optional<robot::LegAngles>& q = leg.legs[leg.solved[i]];
    if (q) robot::set_leg_angles(out.q, side, *q);
    else out.reachable = false;
  }
}

}  // namespace

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  // t_begin + i dt for i = 0..n, and t_end unless the last of them is already there.
  const double last = t_begin + static_cast<double>(n) * dt;
  Scratch buffers;
  std::vector<double>& times = buffers.times;
  times.resize(t_end - last < 1e-9 * dt ? n + 1 : n + 2);
  for (std::size_t i = 0; i < times.size(); ++i) times[i] = i <= n ? t_begin + static_cast<double>(i) * dt : t_end;
  // The time functions of all samples at once, field by field (Sequence::at over the times),
  // then the IK of both legs over them; each Sample is written once.
  StateColumns& states = buffers.states;
  seq.at(times, states);
  const std::array<LegSolutions, 2>& legs = solve_ik(robot, states, buffers);
  // Copies of one default Sample (a Sample built in place is zeroed by `rep stos`, slow to start).
  std::vector<Sample> out(times.size(), Sample{});
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].t = times[i];
    states.get(i, out[i].state);
    set_angles(legs, i, out[i]);
  }
  return out;
}

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  Scratch buffers;
  StateColumns& states = buffers.states;
  states.resize(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const StateFields x = to_fields(out[i].state);
    for (int f = 0; f < field::count; ++f) states.sample(i)[f * StateColumns::K] = x[f];
  }
  const std::array<LegSolutions, 2>& legs = solve_ik(robot, states, buffers);
  for (std::size_t i = 0; i < out.size(); ++i) set_angles(legs, i, out[i]);
}

}  // namespace footlab::planners::wpg
