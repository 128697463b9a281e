#include "planners/discrete/transition_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "support/error.hpp"

namespace footlab::planners::discrete {

TransitionModel::TransitionModel(std::vector<wpg::Placement> steps, double via_z)
    : left(std::move(steps)), swings(left.size(), SwingHeights{via_z, via_z}), start_height(via_z) {
  index();
}

TransitionModel::TransitionModel(std::vector<wpg::Placement> steps, std::vector<SwingHeights> heights, double via_z)
    : left(std::move(steps)), swings(std::move(heights)), start_height(via_z) {
  ensure(swings.size() == left.size(), "TransitionModel: one pair of swing heights per transition");
  index();
}

void TransitionModel::index() {
  heights_.clear();
  for (const SwingHeights& s : swings) heights_.push_back(s.down);
  std::sort(heights_.begin(), heights_.end());
  heights_.erase(std::unique(heights_.begin(), heights_.end()), heights_.end());
  followers_.assign(heights_.size(), {});
  for (std::size_t i = 0; i < swings.size(); ++i) {
    const auto at = std::lower_bound(heights_.begin(), heights_.end(), swings[i].down) - heights_.begin();
    followers_[static_cast<std::size_t>(at)].push_back(static_cast<std::uint32_t>(i));
  }
}

const std::vector<std::uint32_t>& TransitionModel::followers(double up) const {
  static const std::vector<std::uint32_t> none;
  const auto it = std::lower_bound(heights_.begin(), heights_.end(), up);
  if (it == heights_.end() || *it != up) return none;
  return followers_[static_cast<std::size_t>(it - heights_.begin())];
}

std::size_t TransitionModel::height_index(double h) const {
  const auto it = std::lower_bound(heights_.begin(), heights_.end(), h);
  return it != heights_.end() && *it == h ? static_cast<std::size_t>(it - heights_.begin()) : heights_.size();
}

std::optional<std::size_t> TransitionModel::find(const scene::Step& s, robot::Side support, SwingHeights h) const {
  for (std::size_t i = 0; i < size(); ++i) {
    const scene::Step m = step(i, support);
    if (m.x == s.x && m.y == s.y && m.theta_deg == s.theta_deg && swings[i] == h) return i;
  }
  return std::nullopt;
}

bool TransitionModel::single_height() const {
  return std::all_of(swings.begin(), swings.end(),
                     [&](const SwingHeights& s) { return s.down == start_height && s.up == start_height; });
}

scene::Step TransitionModel::step(std::size_t i, robot::Side support) const {
  const wpg::Placement& t = left[i];
  const double sign = support == robot::Side::left ? 1 : -1;
  scene::Step s{t.x, sign * t.y, sign * t.yaw * 180 / std::numbers::pi};
  s.swing_height = swings[i].down;
  return s;
}

double TransitionModel::reach() const {
  double r = 0;
  for (const wpg::Placement& t : left) r = std::max(r, std::hypot(t.x, t.y));
  return r;
}

double TransitionModel::turn(const std::vector<std::size_t>& plan) const {
  double sum = 0;
  for (std::size_t i : plan) sum += turn(i);
  return sum;
}

}  // namespace footlab::planners::discrete
