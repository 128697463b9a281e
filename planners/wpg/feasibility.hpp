#pragma once
// Step feasibility f_sigma of §3.1, eq. (3.3), along a sampled trajectory:
//   f = min( SC_min - sigma_SC, JL_min - sigma_JL, sigma_ZD - max ZD, sigma_VZ - (1/T) int ZD^2 )
// with SC the FCL distance between non-adjacent links, JL the distance to the joint limits,
// and ZD the distance between the reference ZMP and the multibody ZMP of the point masses.
#include <algorithm>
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
// `frames`, those of `previous`, made those of `s` (the next sample): recomputed only where the
// input changed, the same bits as robot::body_frames (see body_frames above).
void next_body_frames(const robot::Robot& robot, const Sample& previous, const Sample& s, robot::BodyFrames& frames);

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
// Within the joint limits up to kJointLimitRounding: the model's steps of ±30° put a hip yaw
// exactly on its limit, and composed in the world frame (a walk's support yaw plus the step's,
// less the waist's) the difference rounds to a few 1e-16 rad either side of it.
inline constexpr double kJointLimitRounding = 1e-12;  // rad
struct KinematicSummary {
  bool reachable = true;
  double min_self_distance = 1e9, min_joint_margin = 1e9;
  bool feasible() const { return reachable && min_self_distance > 0 && min_joint_margin >= -kJointLimitRounding; }
};
KinematicSummary kinematic_summary(const robot::Robot& robot, const robot::SelfCollision& collision,
                                   const std::vector<Sample>& samples, bool stop_at_violation);

// kinematic_summary's scan, one sample at a time (the samples of one motion in order), for a
// check that computes the body frames for other tests too.
class KinematicScan {
 public:
  KinematicScan(const robot::Robot& robot, const robot::SelfCollision& collision) : robot_(&robot), sweep_(collision) {}
  // `frames` (those of s) are read only when s is reachable.
  void add(const Sample& s, const robot::BodyFrames& frames) {
    if (!s.reachable) {
      summary_.reachable = false;
      return;
    }
    summary_.min_joint_margin = std::min(summary_.min_joint_margin, robot::joint_limit_distance(*robot_, s.q));
    summary_.min_self_distance = sweep_.min_distance(frames, summary_.min_self_distance);
  }
  const KinematicSummary& summary() const { return summary_; }

 private:
  const robot::Robot* robot_;
  robot::SelfCollision::Sweep sweep_;
  KinematicSummary summary_;
};

}  // namespace footlab::planners::wpg
