#include "planners/wpg/sequence.hpp"

#include <algorithm>

#include "planners/wpg/waist_drop.hpp"
#include "support/error.hpp"

namespace footlab::planners::wpg {

Sequence::Sequence(std::vector<HalfStep> half_steps) : steps_(std::move(half_steps)) {
  ensure(!steps_.empty(), "Sequence: no half-steps");
  overlaps_.assign(steps_.size() - 1, 0.0);
  initial_.reserve(steps_.size());
  final_.reserve(steps_.size());
  for (const HalfStep& h : steps_) {
    initial_.push_back(h.at(0).values_only());
    final_.push_back(h.at(h.duration()).values_only());
    const StateFields a = to_fields(initial_.back()), b = to_fields(final_.back());
    initial_fields_.push_back(a);
    StateFields& d = final_difference_.emplace_back();
    for (int f = 0; f < field::count; ++f) d[f] = b[f] - a[f];  // as add_difference(final, initial)
  }
  update();
}

void Sequence::set_overlap(std::size_t k, double delta) {
  ensure(k < overlaps_.size(), "Sequence::set_overlap: no such pair");
  ensure(delta >= 0 && delta <= steps_[k].duration(), "Sequence::set_overlap: overlap outside [0, T]");
  overlaps_[k] = delta;
  update();
}

void Sequence::update() {
  starts_.assign(steps_.size(), 0.0);
  base_.assign(steps_.size(), initial_[0]);
  for (std::size_t k = 1; k < steps_.size(); ++k) {
    starts_[k] = starts_[k - 1] + steps_[k - 1].duration() - overlaps_[k - 1];
    base_[k] = base_[k - 1];
    base_[k] += final_[k - 1];
    base_[k] -= initial_[k - 1];
  }
  base_fields_.resize(steps_.size());
  for (std::size_t k = 0; k < steps_.size(); ++k) base_fields_[k] = to_fields(base_[k]);
}

double Sequence::duration() const { return starts_.back() + steps_.back().duration(); }

State Sequence::at(double t) const {
  State s, scratch;
  at(t, s, scratch);
  return s;
}

void Sequence::at(double t, State& s, State& scratch) const {
  // The first half-step still running at t; every earlier one is held at its final value.
  std::size_t first = 0;
  while (first + 1 < steps_.size() && t > starts_[first] + steps_[first].duration()) ++first;
  s = base_[first];
  for (std::size_t k = first; k < steps_.size() && starts_[k] <= t; ++k) {
    const double T = steps_[k].duration();
    const double local = std::min(t - starts_[k], T);
    if (local >= T) {
      s.add_difference(final_[k], initial_[k]);
    } else {
      steps_[k].at(local, scratch);
      s.add_difference(scratch, initial_[k]);
    }
  }
}

[[gnu::target_clones("avx2", "default")]] void Sequence::at_each(const double* t, int m, StateBlock& out) const {
  // As at(t) for each time: s = base_[first] and, in order, for each half-step k running at t,
  // s += f_k(local) - f_k(0), or s += f_k(T) - f_k(0) once it has ended; here field by field
  // over the block, half-step by half-step in the same order.
  constexpr int K = StateBlock::kSize;
  if (m > K) throw InternalError("Sequence::at_each: too many samples");
  if (m <= 0) return;
  StateBlock block;
  double local[K];
  std::size_t first[K];
  std::size_t f = 0;  // the first running half-step: nondecreasing in t
  for (int i = 0; i < m; ++i) {
    if (i > 0 && !(t[i] >= t[i - 1])) throw InternalError("Sequence::at_each: times must be nondecreasing");
    while (f + 1 < steps_.size() && t[i] > starts_[f] + steps_[f].duration()) ++f;
    first[i] = f;
  }
  // s = base_[first], run by run of equal first.
  for (int i0 = 0; i0 < m;) {
    int i1 = i0;
    while (i1 < m && first[i1] == first[i0]) ++i1;
    const StateFields& base = base_fields_[first[i0]];
    for (int c = 0; c < field::count; ++c) std::fill(out.f[c] + i0, out.f[c] + i1, base[c]);
    i0 = i1;
  }
  // Half-step k runs at the samples with first <= k (a prefix) and starts_[k] <= t (a suffix).
  for (std::size_t k = first[0]; k < steps_.size() && starts_[k] <= t[m - 1]; ++k) {
    int lo = 0, hi = m;
    while (lo < m && starts_[k] > t[lo]) ++lo;
    while (hi > lo && first[hi - 1] > k) --hi;
    const double T = steps_[k].duration();
    int ended = lo;  // local >= T from `ended` on (local is nondecreasing)
    for (int i = lo; i < hi; ++i) local[i] = std::min(t[i] - starts_[k], T);
    while (ended < hi && local[ended] < T) ++ended;
    if (ended > lo) {
      steps_[k].at_each(local + lo, ended - lo, block);
      const StateFields& initial = initial_fields_[k];
      for (int c = 0; c < field::count; ++c) {
        double* o = out.f[c];
        const double* v = block.f[c];
        for (int i = lo; i < ended; ++i) o[i] += v[i - lo] - initial[c];
      }
    }
    const StateFields& difference = final_difference_[k];
    for (int c = 0; c < field::count; ++c) {
      double* o = out.f[c];
      for (int i = ended; i < hi; ++i) o[i] += difference[c];
    }
  }
}

std::vector<double> Sequence::breakpoints() const {
  std::vector<double> b;
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    b.push_back(starts_[k]);
    b.push_back(starts_[k] + steps_[k].duration());
  }
  std::sort(b.begin(), b.end());
  b.erase(std::unique(b.begin(), b.end()), b.end());
  return b;
}

Sequence make_walk(const robot::Robot& robot, Side first_support, const std::vector<Placement>& steps,
                   BoundarySolve solve, const std::vector<double>& swing_heights) {
  ensure(!steps.empty(), "make_walk: no steps");
  ensure(swing_heights.empty() || swing_heights.size() == steps.size() || swing_heights.size() == steps.size() + 1,
         "make_walk: one swing height per step (and optionally the final rise's)");
  auto height = [&](std::size_t k) { return k < swing_heights.size() ? swing_heights[k] : robot.gait.via_z; };
  std::vector<HalfStep> h;
  Side support = first_support;
  Placement support_pose{0, 0, 0};
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Placement& step = steps[k];
    // The mirrored step of a right support lowers the waist as much (waist_drop.hpp).
    const double drop = waist_drop(robot, {step.x, robot::lateral_sign(support) * step.y,
                                           robot::lateral_sign(support) * step.yaw});
    // Swing k comes down from its via point; swing k + 1 (the old support foot's) rises to its own.
    h.emplace_back(robot, HalfStepKind::downward, support, support_pose, step, solve, HalfStepShape{height(k), drop});
    const Placement landed = compose(support_pose, step);
    // The old support foot lifts from where it stands, seen from the landed foot.
    h.emplace_back(robot, HalfStepKind::upward, robot::other(support), landed, relative(landed, support_pose), solve,
                   HalfStepShape{height(k + 1), drop});
    support = robot::other(support);
    support_pose = landed;
  }
  return Sequence(std::move(h));
}

}  // namespace footlab::planners::wpg
