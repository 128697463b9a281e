#pragma once
// Isolated half-steps (§4.2.1). An upward half-step goes from double support to the via-point
// posture (swing foot raised at (0, SF_y(T), SF_z(T)) in the support foot's frame); a downward
// one from the via-point posture to double support. With SF_y(T) and SF_z(T) fixed by the
// robot's gait, 3 parameters (x, y, theta) define a half-step: the swing foot's placement on
// the ground in the support foot's frame (at t = 0 upward, at t = T downward).
#include <array>

#include <Eigen/Core>

#include "planners/robot/robot_model.hpp"
#include "planners/wpg/lipm.hpp"
#include "planners/wpg/state_fields.hpp"

namespace footlab::planners::wpg {

using robot::Side;

// A placement on the ground: position and yaw (radians).
struct Placement {
  double x = 0, y = 0, yaw = 0;
};
Placement compose(const Placement& frame, const Placement& local);   // frame * local
Placement relative(const Placement& frame, const Placement& world);  // frame^-1 * world

// The 7 time functions of §4.2 for both feet, in the world frame, with derivatives where the
// checks need them. Feet: (x, y, z, yaw) indexed by Side. The waist's height above the floor
// (constant in §4.2; lowered during the swings of long steps, see HalfStepShape).
struct State {
  Eigen::Vector2d com = Eigen::Vector2d::Zero(), com_velocity = Eigen::Vector2d::Zero(),
                  com_acceleration = Eigen::Vector2d::Zero(), zmp = Eigen::Vector2d::Zero();
  double waist_yaw = 0, waist_z = 0;  // waist_yaw: a half-step's, the mean of the feet's yaws (§4.3.1)
  // The waist's horizontal offset from the CoM: zero in every half-step (§4.2: the waist carries
  // the CoM), set only by the dynamic filter (dynamic_filter.hpp) on a sampled motion. Not part
  // of the sums of a sequence (operator+=, -=).
  Eigen::Vector2d waist_offset = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector4d, 2> foot{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};
  std::array<Eigen::Vector4d, 2> foot_velocity{Eigen::Vector4d::Zero(), Eigen::Vector4d::Zero()};

  State& operator+=(const State& o);
  State& operator-=(const State& o);
  // *this += a - b, component by component (the same bits as `State d = a; d -= b; *this += d;`).
  void add_difference(const State& a, const State& b) {
    com += a.com - b.com, com_velocity += a.com_velocity - b.com_velocity;
    com_acceleration += a.com_acceleration - b.com_acceleration;
    zmp += a.zmp - b.zmp, waist_yaw += a.waist_yaw - b.waist_yaw, waist_z += a.waist_z - b.waist_z;
    for (int i = 0; i < 2; ++i) foot[i] += a.foot[i] - b.foot[i], foot_velocity[i] += a.foot_velocity[i] - b.foot_velocity[i];
  }
  State values_only() const;  // derivatives set to zero (a function held constant)
};

enum class HalfStepKind { upward, downward };
const char* to_string(HalfStepKind kind);

// How the boundary condition x(T) = p(T) is met (§4.2.1). closed_form and dichotomy are the
// thesis's form (cubic ZMP shift, x'(0) and x'(T) not zero but "neglected"); at_rest (the
// default) starts and ends every half-step with the CoM at rest, exactly (lipm.hpp).
enum class BoundarySolve { closed_form, dichotomy, at_rest };

// The two parameters of a half-step beyond the ground placement (§4.2.1): the swing foot's
// height at the via-point posture, SF_z(T), and how far the waist is lowered while the foot is
// on the ground far from the other (the transition's waist drop, waist_drop.hpp). The pendulum
// of the half-step is z_c - waist_drop high: the waist moves vertically only while the CoM rests
// horizontally (during the swing), so the ZMP of the general form x - z x''/(z'' + g) is the
// pendulum's at every instant.
struct HalfStepShape {
  double via_z = 0, waist_drop = 0;
  static HalfStepShape of(const robot::Robot& robot) { return {robot.gait.via_z, 0}; }  // the gait's default
};

class HalfStep {
 public:
  // `support_pose`: the support foot in the world; `ground`: the swing foot's ground placement
  // in the support foot's frame; `shape`: via height and waist drop (via_z <= 0: the gait's).
  HalfStep(const robot::Robot& robot, HalfStepKind kind, Side support, Placement support_pose,
           Placement ground, BoundarySolve solve = BoundarySolve::at_rest, HalfStepShape shape = {});

  HalfStepKind kind() const { return kind_; }
  Side support() const { return support_; }
  const Placement& support_pose() const { return support_pose_; }
  const Placement& ground() const { return ground_; }
  const HalfStepShape& shape() const { return shape_; }
  double duration() const { return T_; }
  const ComAxis& com_x() const { return com_x_; }  // in the support foot's frame
  const ComAxis& com_y() const { return com_y_; }

  // The world-frame state at t in [0, T].
  State at(double t) const;
  void at(double t, State& out) const;  // the same into `out` (every field written)
  // at(t[i]) for the nondecreasing times t[0..m) of [0, T], m <= StateBlock::kSize, into
  // out.f[field][i]: the same bits, each time function evaluated over all m samples in a loop
  // (before, in and after its ramp or shift) that the compiler vectorises.
  void at_each(const double* t, int m, StateBlock& out) const;
  // The swing foot leaves the ground at lift_off() (upward) or touches it at landing()
  // (downward); it moves horizontally only on [horizontal_begin(), horizontal_end()], where it
  // is at least h_clear above the floor.
  double swing_begin() const { return swing_z_.t_begin; }
  double swing_end() const { return swing_z_.t_end; }
  double horizontal_begin() const { return swing_x_.t_begin; }
  double horizontal_end() const { return swing_x_.t_end; }

 private:
  HalfStepKind kind_;
  Side support_;
  Placement support_pose_, ground_;
  HalfStepShape shape_;
  double T_, cos_yaw_ = 1, sin_yaw_ = 0;
  ComAxis com_x_, com_y_;
  SmoothRamp waist_z_, swing_x_, swing_y_, swing_yaw_, swing_z_;
  bool swing_shares_span_ = false;  // swing_x_, swing_y_, swing_yaw_: one B per sample
};

}  // namespace footlab::planners::wpg
