#pragma once
// The finite transition model M_l of §5.1.1 as the planners use it: the left-support
// transitions (yaw in radians), the right-support ones by the symmetry (x, -y, -theta).
#include <vector>

#include "planners/scene/scene.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::discrete {

struct TransitionModel {
  std::vector<wpg::Placement> left;
  std::size_t size() const { return left.size(); }
  // Transition i from a `support` foot, in that foot's frame, in degrees (a STEPS.json step).
  scene::Step step(std::size_t i, robot::Side support) const;
  // The footprint transition i lands from `support` (delta of §5.2).
  scene::Footprint landing(const scene::Footprint& support, std::size_t i) const {
    return scene::successor(support, step(i, support.foot));
  }
  // The largest |(x, y)| of a transition: how far one step can move the support foot's centre.
  double reach() const;
};

}  // namespace footlab::planners::discrete
