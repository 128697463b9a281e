#pragma once
// Step feasibility f_sigma of §3.1, eq. (3.3), along a sampled trajectory:
//   f = min( SC_min - sigma_SC, JL_min - sigma_JL, sigma_ZD - max ZD, sigma_VZ - (1/T) int ZD^2 )
// with SC the FCL distance between non-adjacent links, JL the distance to the joint limits,
// and ZD the distance between the reference ZMP and the multibody ZMP of the point masses.
#include <vector>

#include "planners/robot/body.hpp"
#include "planners/wpg/sampling.hpp"
#include "support/json.hpp"

namespace footlab::planners::wpg {

struct Margins {
  double sc = 0.025;                  // 2.5 cm (§3.1)
  double jl = 3.0 * 3.14159265358979323846 / 180;  // 3 degrees (§3.1)
  double zd = 0.06;                   // m: a parameter ("calibrated through tests"); assumed
  double vz = 0.001;                  // m^2: a parameter; assumed
};

// The multibody ZMP of the point masses (angular momenta of the links neglected), with
// accelerations by finite differences of the sampled positions.
std::vector<Eigen::Vector2d> multibody_zmp(const robot::Robot& robot, const std::vector<Sample>& samples);
// The same from the samples' body frames (`frames[i]` those of samples[i]).
std::vector<Eigen::Vector2d> multibody_zmp(const robot::Robot& robot, const std::vector<Sample>& samples,
                                           const std::vector<robot::BodyFrames>& frames);
std::vector<robot::BodyFrames> body_frames(const robot::Robot& robot, const std::vector<Sample>& samples);

struct Feasibility {
  bool reachable = true;  // IK found at every sample (otherwise every term below is meaningless)
  double min_self_distance = 0, min_joint_margin = 0, max_zmp_deviation = 0, mean_square_deviation = 0;
  double sc_term = 0, jl_term = 0, zd_term = 0, vz_term = 0;
  double f_sigma = 0;  // min of the four terms; -infinity when unreachable
  std::size_t samples = 0;
  support::Json to_json() const;
};

Feasibility evaluate_feasibility(const robot::Robot& robot, const robot::SelfCollision& collision,
                                 const std::vector<Sample>& samples, const Margins& margins = {});

// The kinematic part alone (§5.1.1: "no self-collision and no joint limit violation").
// stop_at_violation: return at the first sample that collides or leaves the limits.
struct KinematicSummary {
  bool reachable = true;
  double min_self_distance = 1e9, min_joint_margin = 1e9;
  bool feasible() const { return reachable && min_self_distance > 0 && min_joint_margin >= 0; }
};
KinematicSummary kinematic_summary(const robot::Robot& robot, const robot::SelfCollision& collision,
                                   const std::vector<Sample>& samples, bool stop_at_violation);

}  // namespace footlab::planners::wpg
