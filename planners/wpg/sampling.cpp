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

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  // t_begin + i dt for i = 0..n, and t_end unless the last of them is already there.
  const double last = t_begin + static_cast<double>(n) * dt;
  // Copies of one default Sample (a Sample built in place is zeroed by `rep stos`, slow to start).
  std::vector<Sample> out(t_end - last < 1e-9 * dt ? n + 1 : n + 2, Sample{});
  // A sample in the same constant piece as the previous one (Sequence::piece_key: nothing
  // moves, e.g. while the CoM rests between two ZMP shifts) copies its state, bit for bit.
  State scratch;
  Sequence::PieceKey previous;
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].t = i <= n ? t_begin + static_cast<double>(i) * dt : t_end;
    const Sequence::PieceKey key = seq.piece_key(out[i].t);
    if (key.same_constant_piece(previous)) out[i].state = out[i - 1].state;
    else seq.at(out[i].t, out[i].state, scratch);
    previous = key;
  }
  solve_ik(robot, out);
  return out;
}

namespace {
bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }
// Do samples i and j give leg `side` the same IK input (waist x, y, yaw; that foot's pose), bit
// for bit? The waist height is the robot's constant.
bool same_leg_input(const State& a, const State& b, int side) {
  return same_bits(a.com.x(), b.com.x()) && same_bits(a.com.y(), b.com.y()) && same_bits(a.waist_yaw, b.waist_yaw) &&
         same_bits(a.foot[side][0], b.foot[side][0]) && same_bits(a.foot[side][1], b.foot[side][1]) &&
         same_bits(a.foot[side][2], b.foot[side][2]) && same_bits(a.foot[side][3], b.foot[side][3]);
}


// cos and sin of a yaw of every sample, computed once per run of equal yaws (bit for bit: the
// same polynomial_sincos, vectorised across the runs): run[i] holds sample i's.
struct YawRuns {
  std::vector<robot::YawPose> pose;  // yaw, cos_yaw, sin_yaw of each run
  std::vector<std::uint32_t> run;
};
template <class Yaw>
YawRuns yaw_runs(const std::vector<Sample>& out, Yaw yaw_of) {
  YawRuns r;
  r.run.resize(out.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double yaw = yaw_of(out[i].state);
    if (r.pose.empty() || !same_bits(yaw, r.pose.back().yaw)) r.pose.emplace_back().yaw = yaw;
    r.run[i] = static_cast<std::uint32_t>(r.pose.size() - 1);
  }
  robot::set_cos_sin(r.pose);
  return r;
}
}  // namespace

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  // Per leg, the IK runs only on the samples whose input differs from the previous sample's
  // (a leg stands still while only the other foot swings, and both while the CoM rests between
  // two ZMP shifts): the IK is a function of its input, so a repeated input repeats its angles
  // bit for bit. Over those samples: the waist and foot poses, then the IK of all of them at
  // once, vectorised across poses.
  const YawRuns waist_yaw = yaw_runs(out, [](const State& s) { return s.waist_yaw; });
  std::vector<robot::YawPose> waists, feet;
  std::vector<std::optional<robot::LegAngles>> legs;
  waists.reserve(out.size()), feet.reserve(out.size()), legs.reserve(out.size());
  std::vector<std::uint32_t> solved(out.size());  // sample i takes legs[solved[i]]
  for (Side side : {Side::right, Side::left}) {
    const int sd = static_cast<int>(side);
    const YawRuns foot_yaw = yaw_runs(out, [sd](const State& s) { return s.foot[sd][3]; });
    waists.clear(), feet.clear();
    for (std::size_t i = 0; i < out.size(); ++i) {
      const State& s = out[i].state;
      if (i == 0 || !same_leg_input(s, out[i - 1].state, sd)) {
        robot::YawPose w = waist_yaw.pose[waist_yaw.run[i]], f = foot_yaw.pose[foot_yaw.run[i]];
        w.p = {s.com.x(), s.com.y(), robot.gait.waist_height};
        f.p = s.foot[sd].head<3>();
        waists.push_back(w), feet.push_back(f);
      }
      solved[i] = static_cast<std::uint32_t>(waists.size() - 1);
    }
    legs.resize(waists.size());
    robot::flat_leg_ik(robot, side, waists, feet, legs);
    for (std::size_t i = 0; i < out.size(); ++i) {
      const std::optional<robot::LegAngles>& q = legs[solved[i]];
      if (q) robot::set_leg_angles(out[i].q, side, *q);
      else out[i].reachable = false;
    }
  }
}

}  // namespace footlab::planners::wpg
