#include "planners/discrete/swept_baselines.hpp"

#include <algorithm>
#include <limits>

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/capsule.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

namespace footlab::planners::discrete {

namespace {

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

// Every body of the sweep as an FCL shape and its pose (a capsule along its segment).
struct PlacedShapes {
  std::vector<Geometry> geometry;
  std::vector<fcl::Transform3d> pose;
};

PlacedShapes place(const LowerLegSweep& sweep) {
  PlacedShapes out;
  for (const auto& c : sweep.shins) {
    const Eigen::Vector3d axis = c.b - c.a;
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    // FCL's capsule lies along its z axis: turn z onto the segment.
    tf.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
    tf.translation() = (c.a + c.b) / 2;
    out.geometry.push_back(std::make_shared<fcl::Capsuled>(c.radius, axis.norm()));
    out.pose.push_back(tf);
  }
  for (const auto& b : sweep.feet) {
    fcl::Transform3d tf = fcl::Transform3d::Identity();
    tf.linear() = b.R;
    tf.translation() = b.centre;
    out.geometry.push_back(std::make_shared<fcl::Boxd>(2 * b.half));
    out.pose.push_back(tf);
  }
  return out;
}

fcl::Transform3d at(const Eigen::Vector3d& p) {
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.translation() = p;
  return tf;
}

}  // namespace

struct ThesisDirectDistance::Bodies {
  PlacedShapes shapes;
  fcl::Sphered point{0.0};
};

ThesisDirectDistance::ThesisDirectDistance(const LowerLegSweep& sweep, double margin)
    : bodies_(std::make_unique<Bodies>()), margin_(margin) {
  bodies_->shapes = place(sweep);
}

ThesisDirectDistance::~ThesisDirectDistance() = default;

double ThesisDirectDistance::operator()(const Eigen::Vector3d& p) const {
  const fcl::Transform3d tp = at(p);
  fcl::DistanceRequestd request;
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < bodies_->shapes.geometry.size(); ++i) {
    fcl::DistanceResultd result;
    const double d = fcl::distance(&bodies_->point, tp, bodies_->shapes.geometry[i].get(), bodies_->shapes.pose[i],
                                   request, result);
    best = std::min(best, std::max(d, 0.0));
  }
  return best - margin_;
}

struct BroadphaseDirectDistance::Tree {
  PlacedShapes shapes;
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  std::shared_ptr<fcl::Sphered> point = std::make_shared<fcl::Sphered>(0.0);
};

BroadphaseDirectDistance::BroadphaseDirectDistance(const LowerLegSweep& sweep, double margin)
    : tree_(std::make_unique<Tree>()), margin_(margin) {
  tree_->shapes = place(sweep);
  std::vector<fcl::CollisionObjectd*> raw;
  for (std::size_t i = 0; i < tree_->shapes.geometry.size(); ++i) {
    tree_->objects.push_back(std::make_unique<fcl::CollisionObjectd>(tree_->shapes.geometry[i], tree_->shapes.pose[i]));
    raw.push_back(tree_->objects.back().get());
  }
  tree_->manager.registerObjects(raw);
  tree_->manager.setup();
}

BroadphaseDirectDistance::~BroadphaseDirectDistance() = default;

double BroadphaseDirectDistance::operator()(const Eigen::Vector3d& p) const {
  fcl::CollisionObjectd query(tree_->point, at(p));
  fcl::DefaultDistanceData<double> data;
  tree_->manager.distance(&query, &data, fcl::DefaultDistanceFunction<double>);
  return std::max(data.result.min_distance, 0.0) - margin_;
}

}  // namespace footlab::planners::discrete
