#pragma once
// Sizing the hybrid bounding box from the robot, and verifying Φ's parameters (§6.7).
//
// An admitted pair of feet: the two feet of a double support that the continuous planner can
// produce — positions in Φ_L(δ) and Φ_R(δ) of one configuration (|δ| <= delta_max), yaws
// within the tolerance of Φ's orientation, and an acceptable stance (E_L, E_R of §6.2 with the
// interiors of Def. 6.5.1, decided exactly). Around a double support (S, O) the walk is one
// transition <Q_S, relative(S, O), Q_O> of §5.1.1: O lands (downward half-step), S lifts
// (upward half-step). Every raw step of the planner is an upward half-step of one double
// support followed by a downward one of the next, so these transitions cover all its motion.
#include <cstdint>
#include <vector>

#include "planners/continuous/model.hpp"
#include "planners/wpg/half_step.hpp"
#include "support/json.hpp"

namespace footlab::planners::continuous {

struct AdmittedPair {
  geometry::PhiConfig config;  // Φ at the origin, θ = 0
  geometry::FootPose left, right;
};
// Uniform positions in the parts, uniform yaws, rejected until the stance is acceptable.
AdmittedPair sample_admitted_pair(const ContinuousModel& model, std::uint64_t seed);
bool stance_admitted(const ContinuousModel& model, const geometry::Stance& stance);  // exact E sets
// The landing foot `other` in the frame of the support foot `support` (yaw in radians, in [-π, π]).
wpg::Placement relative_placement(const geometry::FootPose& support, const geometry::FootPose& other);

// The extents of the robot's bodies over the raw (∩-shaped) transitions of `pairs` admitted
// pairs (both supports each): below h_m, per leg, in the frame of the foot's placement; above
// h_m (legs, waist, the upper-body envelope), in Φ's frame.
struct BoxMeasurement {
  LowerBox lower;
  UpperBox upper;  // `top` is not measured (the robot file has no upper body): 0
  std::size_t transitions = 0, samples = 0, unreachable_samples = 0;
  support::Json to_json() const;
};
BoxMeasurement measure_boxes(const robot::Robot& robot, const ContinuousModel& model, std::size_t pairs,
                             std::uint64_t seed, int jobs);
// The recorded box holds the measured one.
bool box_holds(const LowerBox& recorded, const LowerBox& measured);
bool box_holds(const UpperBox& recorded, const UpperBox& measured);

// f_σ (eq. 3.3, `wpg step`) of the transitions of admitted pairs, with the robot's own gait (the
// notion of stepping capability the discrete planner uses) and with the ∩-shaped raw gait.
struct PairVerification {
  std::size_t pairs = 0, transitions = 0;
  double worst_f_sigma = 1e9, worst_raw_f_sigma = 1e9;
  wpg::Placement worst_step, worst_raw_step;
  support::Json worst_terms, worst_raw_terms;  // wpg::Feasibility of the worst transitions
  bool raw_kinematic = true;  // every raw transition reachable, within limits, no self-collision
  support::Json to_json() const;
};
PairVerification verify_pairs(const robot::Robot& robot, const ContinuousModel& model, std::size_t pairs,
                              std::uint64_t seed, int jobs, bool progress = false);

}  // namespace footlab::planners::continuous
