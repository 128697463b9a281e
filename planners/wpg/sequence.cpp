#include "planners/wpg/sequence.hpp"

#include <algorithm>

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

Sequence::PieceKey Sequence::piece_key(double t) const {
  PieceKey key;
  // The same half-steps as at(t).
  while (key.first + 1 < steps_.size() && t > starts_[key.first] + steps_[key.first].duration()) ++key.first;
  for (std::size_t k = key.first; k < steps_.size() && starts_[k] <= t; ++k) {
    if (key.count == key.piece.size()) return key;  // not constant
    const double T = steps_[k].duration(), local = std::min(t - starts_[k], T);
    const int piece = local >= T ? 1000 : steps_[k].constant_piece(local);  // 1000: final_[k]
    if (piece < 0) return key;
    key.piece[key.count++] = piece;
  }
  key.constant = true;
  return key;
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
                   BoundarySolve solve) {
  ensure(!steps.empty(), "make_walk: no steps");
  std::vector<HalfStep> h;
  Side support = first_support;
  Placement support_pose{0, 0, 0};
  for (const Placement& step : steps) {
    h.emplace_back(robot, HalfStepKind::downward, support, support_pose, step, solve);
    const Placement landed = compose(support_pose, step);
    // The old support foot lifts from where it stands, seen from the landed foot.
    h.emplace_back(robot, HalfStepKind::upward, robot::other(support), landed,
                   relative(landed, support_pose), solve);
    support = robot::other(support);
    support_pose = landed;
  }
  return Sequence(std::move(h));
}

}  // namespace footlab::planners::wpg
