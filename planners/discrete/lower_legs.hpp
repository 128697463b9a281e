#pragma once
// The lower-leg test of a transition (§5.1.2, §5.4), behind TransitionChecker's LowerLegTest:
//  - points: the obstacle points near the transition (a Boost.Geometry R-tree of the boxes'
//    surface points) tested one by one against a swept volume's sign, either the approximation
//    V_z of planners/discrete/swept_volume.hpp or the direct C_z (distance to the lower-leg
//    bodies at every sample, minus the margin), the thesis's "normal evaluation";
//  - mesh: the zero-level meshes of the approximations against the boxes with FCL's BVH
//    collision (the PQP variant of §5.4).
#include <atomic>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "planners/discrete/swept_volume.hpp"
#include "planners/discrete/transition_checker.hpp"

namespace footlab::planners::discrete {

// Obstacle points in an R-tree.
class ObstaclePoints {
 public:
  explicit ObstaclePoints(std::vector<Eigen::Vector3d> points);
  ~ObstaclePoints();
  std::size_t size() const { return points_.size(); }
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  // The points inside `box` of the frame of `support` (x, y, yaw of the sole, z up), expressed
  // in that frame, appended to `out`.
  void query(const scene::Footprint& support, const Box3& box, std::vector<Eigen::Vector3d>& out) const;

 private:
  struct Index;
  std::vector<Eigen::Vector3d> points_;
  std::unique_ptr<Index> index_;
};

// The sign of one swept volume per transition of the left model, at a point of the left
// support foot's frame.
class SweptSign {
 public:
  virtual ~SweptSign() = default;
  virtual const char* name() const = 0;
  virtual Box3 bounds(std::size_t transition) const = 0;  // every point outside is outside the volume
  virtual bool inside(std::size_t transition, const Eigen::Vector3d& p_left) const = 0;
};

// V_z <= 0 of the approximations.
class ApproximateSign : public SweptSign {
 public:
  explicit ApproximateSign(std::shared_ptr<const SweptVolumes> volumes) : volumes_(std::move(volumes)) {}
  const char* name() const override { return "points (swept-volume approximation)"; }
  Box3 bounds(std::size_t transition) const override { return volumes_->bounds(transition); }
  bool inside(std::size_t transition, const Eigen::Vector3d& p) const override {
    return volumes_->inside(transition, p);
  }

 private:
  std::shared_ptr<const SweptVolumes> volumes_;
};

// C_z <= 0 by direct evaluation.
class DirectSign : public SweptSign {
 public:
  // Samples every transition of `model` every `dt` (<= 0: the gait's sample_dt).
  DirectSign(const robot::Robot& robot, const TransitionModel& model, double margin = kThesisMargin, double dt = 0,
             int jobs = 1);
  const char* name() const override { return "points (direct distance to the bodies)"; }
  Box3 bounds(std::size_t transition) const override { return bounds_[transition]; }
  bool inside(std::size_t transition, const Eigen::Vector3d& p) const override {
    return distances_[transition].within_margin(p);
  }

 private:
  std::vector<SweptDistance> distances_;
  std::vector<Box3> bounds_;
};

class PointLowerLegs : public LowerLegTest {
 public:
  PointLowerLegs(std::shared_ptr<const ObstaclePoints> points, std::shared_ptr<const SweptSign> sign)
      : points_(std::move(points)), sign_(std::move(sign)) {}
  const char* name() const override { return sign_->name(); }
  // Thread-safe: one PointLowerLegs serves the checkers of every thread.
  bool free(const scene::Footprint& support, std::size_t transition) const override;
  // Point tests made so far (calls to the sign), by every thread.
  std::uint64_t point_tests() const { return point_tests_.load(std::memory_order_relaxed); }

 private:
  std::shared_ptr<const ObstaclePoints> points_;
  std::shared_ptr<const SweptSign> sign_;
  mutable std::atomic<std::uint64_t> point_tests_{0};
};

class MeshLowerLegs : public LowerLegTest {
 public:
  MeshLowerLegs(const SweptVolumes& volumes, const scene::Scene& scene);
  ~MeshLowerLegs() override;
  const char* name() const override { return "mesh (FCL BVH of the swept meshes against the boxes)"; }
  bool free(const scene::Footprint& support, std::size_t transition) const override;

 private:
  struct Meshes;
  std::unique_ptr<Meshes> meshes_;
  scene::BoxObstacles boxes_;
};

}  // namespace footlab::planners::discrete
