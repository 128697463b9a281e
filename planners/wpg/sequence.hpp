#pragma once
// Sequences of half-steps with overlaps (§4.2.2). Half-step k starts at s_k = sum_{j<k}
// (T - Delta_j); every time function of the sequence is
//   f(t) = f_1(0) + sum_k [ f_k(clamp(t - s_k, 0, T)) - f_k(0) ],
// which for two half-steps is g^1_Delta(f_1) + g^2_Delta(f_2) of eqs. (4.21)-(4.22) (up to the
// constant f_1(0) that (4.22) leaves out by taking f_1(T) = f_2(0) = 0 as origin), and for
// more half-steps the same operators applied pair by pair. Z is linear, so the ZMP of the sum
// is the sum of the ZMPs (4.23).
#include <array>
#include <vector>

#include "planners/wpg/half_step.hpp"

namespace footlab::planners::wpg {

class Sequence {
 public:
  Sequence() = default;
  explicit Sequence(std::vector<HalfStep> half_steps);  // raw: every overlap 0

  std::size_t size() const { return steps_.size(); }
  const HalfStep& half_step(std::size_t k) const { return steps_[k]; }
  const std::vector<double>& overlaps() const { return overlaps_; }  // size() - 1 of them
  // Delta_k, between half-steps k and k+1; InternalError outside [0, T].
  void set_overlap(std::size_t k, double delta);
  double start(std::size_t k) const { return starts_[k]; }
  double duration() const;

  State at(double t) const;
  // The same into `out`, with `scratch` for the half-steps' states (no allocation, no State
  // built per call: the sampling loop, sampling.cpp).
  void at(double t, State& out, State& scratch) const;
  // at(t[i]) for the nondecreasing times t[0..m), m <= StateBlock::kSize, into out.f[field][i]:
  // the same bits, each half-step's terms evaluated over the block (HalfStep::at_each).
  void at_each(const double* t, int m, StateBlock& out) const;
  // Times where some half-step begins or ends. In the thesis's form x' jumps there (x'(0),
  // x'(T) are not zero, §4.2.1), so Z holds only on each open piece between them; at rest the
  // sequence is C^2 across them.
  std::vector<double> breakpoints() const;

 private:
  void update();
  std::vector<HalfStep> steps_;
  std::vector<double> overlaps_, starts_;
  std::vector<State> base_;  // f_1(0) + sum_{j<k} (f_j(T) - f_j(0)), values only
  std::vector<State> initial_;  // f_k(0), values only
  std::vector<State> final_;  // f_k(T), values only
  // The same as fields, for the batch form: base_, initial_ and final_ - initial_.
  std::vector<StateFields> base_fields_, initial_fields_, final_difference_;
};

// A walk: transitions <Q_s, (x, y, theta), Q_s'> (§5.1.1), each a downward half-step followed by
// an upward one, each step in the current support foot's frame. The walk starts in the
// via-point posture on `first_support` with that foot at the world origin. `swing_heights`
// (empty: the gait's via_z throughout) gives the via-point height SF_z(T) of each step's swing:
// swing k rises in the upward half-step of transition k - 1 (or is the start posture, k = 0) and
// comes down in the downward one of transition k; the walk ends in the via-point posture at
// via_z, or at swing_heights[n] when n + 1 heights are given (n steps). Each transition lowers the waist by its waist_drop (waist_drop.hpp).
Sequence make_walk(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps,
                   BoundarySolve solve = BoundarySolve::at_rest, const std::vector<double>& swing_heights = {});

}  // namespace footlab::planners::wpg
