#include "planners/wpg/sampling.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace footlab::planners::wpg {

robot::Pose waist_pose(const robot::Robot&, const State& s) {
  return robot::yaw_pose(s.com.x() + s.waist_offset.x(), s.com.y() + s.waist_offset.y(), s.waist_z, s.waist_yaw);
}

double com_height(const robot::Robot& robot, const State& s) {
  return robot.gait.z_c - (robot.gait.waist_height - s.waist_z);
}

robot::Pose foot_pose(const State& s, Side side) {
  const Eigen::Vector4d& f = s.foot[static_cast<int>(side)];
  return robot::yaw_pose(f[0], f[1], f[2], f[3]);
}

namespace {

constexpr int K = StateBlock::kSize;

// Both legs' joint angles at the samples of one block, field by field: q[side][j][i], and
// whether leg `side` of sample i has a solution.
struct LegBlock {
  alignas(64) double q[2][robot::kLegJoints][K];
  bool reachable[2][K];
};

// Whether field f of the m >= 1 samples of `s` is the same at all of them, bit for bit.
bool constant_field(const StateBlock& s, int f, int m) {
  const std::uint64_t first = std::bit_cast<std::uint64_t>(s.f[f][0]);
  std::uint64_t differ = 0;
  for (int i = 1; i < m; ++i) differ |= std::bit_cast<std::uint64_t>(s.f[f][i]) ^ first;
  return differ == 0;
}

// The IK of both legs at the m samples of `s` (robot::flat_leg_ik, vectorised across the block):
// the waist at the CoM horizontally, at the state's waist height, with the waist yaw; each foot
// flat at its pose; the cosines and sines of the three yaws by robot::cos_sin. A leg whose input
// (waist x, y, yaw; that foot's pose) is the same at every sample of the block (it stands still
// while the other foot swings, and both do while the CoM rests between two ZMP shifts) is solved
// at the first sample only: the IK is a function of its input, so the others repeat its angles
// bit for bit.
void solve_block(const robot::Robot& robot, const StateBlock& s, int m, LegBlock& out) {
  alignas(64) double c[3][K], sn[3][K];  // cos, sin of the yaws: [side] of the feet, [2] of the waist
  robot::cos_sin(s.f[field::waist_yaw], m, c[2], sn[2]);
  const robot::YawPoseFields waist{s.f[field::com_x], s.f[field::com_y], s.f[field::waist_z], s.f[field::waist_yaw],
                                   c[2], sn[2]};
  const bool still_waist = constant_field(s, field::com_x, m) && constant_field(s, field::com_y, m) &&
                           constant_field(s, field::waist_z, m) && constant_field(s, field::waist_yaw, m);
  for (Side side : {Side::right, Side::left}) {
    const int l = static_cast<int>(side), foot = field::foot + 4 * l;
    const bool still = still_waist && constant_field(s, foot, m) && constant_field(s, foot + 1, m) &&
                       constant_field(s, foot + 2, m) && constant_field(s, foot + 3, m);
    const int solved = still ? 1 : m;
    robot::cos_sin(s.f[foot + 3], solved, c[l], sn[l]);
    const robot::YawPoseFields pose{s.f[foot], s.f[foot + 1], s.f[foot + 2], s.f[foot + 3], c[l], sn[l]};
    robot::LegAngleFields angles{{}, out.reachable[l]};
    for (int j = 0; j < robot::kLegJoints; ++j) angles.q[j] = out.q[l][j];
    robot::flat_leg_ik(robot, side, waist, pose, static_cast<std::size_t>(solved), angles);
    if (!still) continue;
    for (int j = 0; j < robot::kLegJoints; ++j) std::fill(out.q[l][j] + 1, out.q[l][j] + m, out.q[l][j][0]);
    std::fill(out.reachable[l] + 1, out.reachable[l] + m, out.reachable[l][0]);
  }
}

// The joint angles of sample i of the block (`reachable` cleared, and that leg's angles left as
// they are, if a leg has no solution).
void set_angles(const LegBlock& legs, int i, Sample& out) {
  for (Side side : {Side::right, Side::left}) {
    const int l = static_cast<int>(side);
    if (!legs.reachable[l][i]) {
      out.reachable = false;
      continue;
    }
    for (int j = 0; j < robot::kLegJoints; ++j) out.q[robot::joint_index(side, j)] = legs.q[l][j][i];
  }
}

}  // namespace

std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt, double t_begin,
                           double t_end) {
  if (t_end < 0) t_end = seq.duration();
  const std::size_t n = static_cast<std::size_t>(std::floor((t_end - t_begin) / dt + 1e-9));
  // t_begin + i dt for i = 0..n, and t_end unless the last of them is already there.
  const double last = t_begin + static_cast<double>(n) * dt;
  const std::size_t count = t_end - last < 1e-9 * dt ? n + 1 : n + 2;
  // Block by block of K samples, so that the working set stays in the first-level cache: the
  // time functions field by field (Sequence::at_each), the IK of both legs over the block, then
  // each Sample of the block written once (a copy of one default Sample, then its fields).
  std::vector<Sample> out;
  out.reserve(count);
  const Sample blank{};
  StateBlock states;
  LegBlock legs;
  double t[K];
  for (std::size_t begin = 0; begin < count; begin += K) {
    const int m = static_cast<int>(std::min<std::size_t>(K, count - begin));
    for (int i = 0; i < m; ++i) {
      const std::size_t k = begin + static_cast<std::size_t>(i);
      t[i] = k <= n ? t_begin + static_cast<double>(k) * dt : t_end;
    }
    seq.at_each(t, m, states);
    solve_block(robot, states, m, legs);
    for (int i = 0; i < m; ++i) {
      Sample& s = out.emplace_back(blank);
      s.t = t[i];
      states.get(i, s.state);
      set_angles(legs, i, s);
    }
  }
  return out;
}

void solve_ik(const robot::Robot& robot, std::vector<Sample>& out) {
  StateBlock states;
  LegBlock legs;
  for (std::size_t begin = 0; begin < out.size(); begin += K) {
    const int m = static_cast<int>(std::min<std::size_t>(K, out.size() - begin));
    for (int i = 0; i < m; ++i) {
      const State& state = out[begin + i].state;
      const StateFields x = to_fields(state);
      for (int f = 0; f < field::count; ++f) states.f[f][i] = x[f];
      states.f[field::com_x][i] += state.waist_offset.x();  // the waist's place (solve_block)
      states.f[field::com_y][i] += state.waist_offset.y();
    }
    solve_block(robot, states, m, legs);
    for (int i = 0; i < m; ++i) set_angles(legs, i, out[begin + i]);
  }
}

}  // namespace footlab::planners::wpg
