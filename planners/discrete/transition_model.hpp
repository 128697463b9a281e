#pragma once
// The finite transition model M_l of §5.1.1 as the planners use it: the left-support
// transitions (yaw in radians), the right-support ones by the symmetry (x, -y, -theta). Each
// transition also carries the via-point heights SF_z(T) (§4.2.1) of the swing it brings down and
// of the one it raises, so that a plan can swing high only where it steps over something: a
// transition may follow another only if it brings down the swing that one raised (the height of
// the via-point posture between them).
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "planners/scene/scene.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::discrete {

struct SwingHeights {
  double down = 0, up = 0;  // m
  bool operator==(const SwingHeights&) const = default;
};

struct TransitionModel {
  std::vector<wpg::Placement> left;
  std::vector<SwingHeights> swings;  // one per transition of `left`
  double start_height = 0;           // the via point of the start posture (the gait's via_z)

  TransitionModel() = default;
  // Every transition at one via-point height (the thesis's model: Q_left and Q_right fixed).
  TransitionModel(std::vector<wpg::Placement> steps, double via_z);
  TransitionModel(std::vector<wpg::Placement> steps, std::vector<SwingHeights> heights, double via_z);

  std::size_t size() const { return left.size(); }
  // Transition i from a `support` foot, in that foot's frame, in degrees (a STEPS.json step).
  scene::Step step(std::size_t i, robot::Side support) const;
  // The footprint transition i lands from `support` (delta of §5.2).
  scene::Footprint landing(const scene::Footprint& support, std::size_t i) const {
    return scene::successor(support, step(i, support.foot));
  }
  // The largest |(x, y)| of a transition: how far one step can move the support foot's centre.
  double reach() const;
  // How far transition i turns the landing foot from the support foot's orientation (rad, >= 0).
  // The swing foot passes the via point parallel to the support foot (Q_left, Q_right of
  // §4.2.1), so it turns by this much on the way down, and again on the next step's way up.
  double turn(std::size_t i) const { return std::abs(left[i].yaw); }
  // The sum of turn() over a plan's transitions (rad).
  double turn(const std::vector<std::size_t>& plan) const;
  // The transitions that may follow one that raised its swing to `up` (or the start posture:
  // start_height): those that bring a swing of that height down. Their indices, increasing.
  const std::vector<std::uint32_t>& followers(double up) const;
  // The height the swing raised by transition i is at, in the via-point posture after it.
  double height_after(std::size_t i) const { return swings[i].up; }
  // Whether every transition swings at the start height (a model of one height).
  bool single_height() const;
  // The rank of `h` among the heights transitions bring down (their count if it is none of them).
  std::size_t height_index(double h) const;
  // The heights transitions bring down, increasing.
  const std::vector<double>& heights() const { return heights_; }
  // The transition that is `step` from a `support` foot (exactly: plans store the model's values)
  // with these swing heights, if the model has it.
  std::optional<std::size_t> find(const scene::Step& step, robot::Side support, SwingHeights heights) const;

 private:
  void index();
  std::vector<double> heights_;                          // distinct "down" heights, increasing
  std::vector<std::vector<std::uint32_t>> followers_;    // by heights_
};

}  // namespace footlab::planners::discrete
