#pragma once
// Sampled lower-body trajectories: the state of the 7 time functions at a fixed step and the
// 12 joint angles by the analytic inverse kinematics (§4.2: the waist carries the CoM at the
// state's waist height, pitch and roll zero; the feet stay flat: robot::flat_leg_ik).
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/wpg/sequence.hpp"

namespace footlab::planners::wpg {

struct Sample {
  double t = 0;
  State state;
  robot::JointVector q{};
  bool reachable = true;  // both legs' IK succeeded
};

robot::Pose waist_pose(const robot::Robot& robot, const State& s);
robot::Pose foot_pose(const State& s, Side side);
// The pendulum's CoM height: z_c with the waist at the gait's waist_height, lowered with the waist.
double com_height(const robot::Robot& robot, const State& s);

// Samples at t_begin, t_begin + dt, ... and always the end time t_end (< 0: the duration).
std::vector<Sample> sample(const robot::Robot& robot, const Sequence& seq, double dt,
                           double t_begin = 0, double t_end = -1);
// The joint angles q (and `reachable`) of samples whose states are set, by the flat-foot IK, the
// waist at the CoM plus the state's waist_offset (the dynamic filter's, dynamic_filter.hpp).
void solve_ik(const robot::Robot& robot, std::vector<Sample>& samples);

}  // namespace footlab::planners::wpg
