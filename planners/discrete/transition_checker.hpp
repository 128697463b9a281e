#pragma once
// Collision checking of one transition from one state (§5.2, §5.3, Fig. 5.10): the landing
// sole against the holes and the floor's bounds (exact), the lower legs (from the knees down)
// against the obstacles near the transition through a LowerLegTest (the swept-volume
// approximation, the swept meshes, or the direct distance to the bodies at every sample), and
// the upper body (above the knees) against the boxes by one bounding box. Counts its checks.
#include <cstdint>
#include <memory>
#include <vector>

#include "planners/discrete/exact_edge.hpp"
#include "planners/discrete/transition_model.hpp"
#include "planners/discrete/upper_body.hpp"
#include "planners/scene/box_collision.hpp"
#include "planners/scene/scene.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::discrete {

using robot::Side;

// The lower legs of transition `transition` (an index of the left model, mirrored for a right
// support) started from `support` in the world: do they stay clear of the scene's obstacles?
class LowerLegTest {
 public:
  virtual ~LowerLegTest() = default;
  virtual const char* name() const = 0;
  virtual bool free(const scene::Footprint& support, std::size_t transition) const = 0;
};

struct CheckCounts {
  std::uint64_t checks = 0;           // transitions checked
  std::uint64_t sole_rejections = 0;  // landing sole on a hole or off the floor
  std::uint64_t upper_body_rejections = 0;
  std::uint64_t lower_leg_rejections = 0;
  std::uint64_t exact_checks = 0;      // transitions of candidate plans checked exactly (verified)
  std::uint64_t exact_rejections = 0;  // of which failed: the fast tests had let them through
};

class StepVerifier;

class TransitionChecker {
 public:
  // `upper` may be null (no upper-body test).
  TransitionChecker(const robot::Robot& robot, const scene::Scene& scene, TransitionModel model,
                    std::shared_ptr<const LowerLegTest> lower_legs, std::shared_ptr<const UpperBodyBoxes> upper);

  // Is transition `transition` from the support foot `support` collision-free? (counted) The fast
  // tests above, and false for a transition `verified` has rejected from that footprint.
  bool free(const scene::Footprint& support, std::size_t transition);
  // The exact check of a transition of a candidate plan (step_verifier.hpp), remembered per
  // footprint and transition; true when the checker has no verifier. A planner calls it on every
  // step of a plan before returning it.
  bool verified(const scene::Footprint& support, std::size_t transition);
  void set_verifier(std::shared_ptr<const StepVerifier> verifier) { verifier_ = std::move(verifier); }
  bool has_verifier() const { return verifier_ != nullptr; }
  const TransitionModel& model() const { return model_; }
  const CheckCounts& counts() const { return counts_; }
  const char* lower_leg_mode() const { return lower_legs_->name(); }

 private:
  const robot::Robot& robot_;
  const scene::Scene& scene_;
  TransitionModel model_;
  std::shared_ptr<const LowerLegTest> lower_legs_;
  std::shared_ptr<const UpperBodyBoxes> upper_;
  std::shared_ptr<const StepVerifier> verifier_;
  // verified()'s answers, by the exact footprint and transition.
  ExactEdgeMap<bool> verdicts_;
  CheckCounts counts_;
};

}  // namespace footlab::planners::discrete
