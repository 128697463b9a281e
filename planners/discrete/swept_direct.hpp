#pragma once
// The direct swept-volume function C_z of §5.1.2: for a transition z = <Q_left, (x, y, theta),
// Q_right> of the model, C_z(p) is the distance from p to the lower legs (from the knees down:
// both shins and both feet, the robot's collision shapes) over every sample of z's trajectory,
// minus a margin (1 cm in the thesis). Points are given in the frame of the support foot at the
// start of the transition (the walk of wpg::make_walk starts with that foot at the origin).
//
// Inside a body we use the signed distance (minus the penetration depth) instead of 0: the sign
// of C_z, which is all the approximation and the planners use, is the thesis's everywhere, and
// the values stay informative inside, which helps the local fits of §3.3.4.
//
// A right-support transition <Q_right, (x, -y, -theta), Q_left> is the mirror image y -> -y of
// the left one (§5.1.1, §5.1.2): its C at p is the left one's at mirror(p).
#include <array>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "planners/discrete/transition_model.hpp"
#include "planners/robot/robot_model.hpp"
#include "planners/wpg/half_step.hpp"

namespace footlab::planners::discrete {

using robot::Side;

inline constexpr double kThesisMargin = 0.01;  // m (§5.1.2)

inline Eigen::Vector3d mirror(const Eigen::Vector3d& p) { return {p.x(), -p.y(), p.z()}; }
// The point at which the left-support volume is read for a point of a `support` transition.
inline Eigen::Vector3d to_left_frame(const Eigen::Vector3d& p, Side support) {
  return support == Side::left ? p : mirror(p);
}

// The lower-leg bodies at every sample of a transition's trajectory, in the frame of the support
// foot at the start: the shins as capsules (segment a-b, radius), the feet as boxes.
struct LowerLegSweep {
  struct Capsule {
    Eigen::Vector3d a, b;
    double radius = 0;
  };
  struct Box {
    Eigen::Vector3d centre;
    Eigen::Matrix3d R;   // columns: the box's axes
    Eigen::Vector3d half;
  };
  std::vector<Capsule> shins;  // two per sample
  std::vector<Box> feet;       // two per sample, repeated poses of a foot at rest removed
  std::size_t samples = 0;     // trajectory samples
  double dt = 0;

  // The axis-aligned box that holds every body.
  std::array<Eigen::Vector3d, 2> bounds() const;
};

// Samples the walk <Q_support, step, Q_other> (wpg::make_walk) every `dt` seconds (<= 0: the
// robot's gait.sample_dt) and places the lower-leg bodies; InputError naming `where` when the
// inverse kinematics fails at some sample.
// `heights`: the via-point heights of the swings it brings down and raises (0: the gait's via_z).
LowerLegSweep sweep_lower_legs(const robot::Robot& robot, const wpg::Placement& step, Side support = Side::left,
                               double dt = 0, const std::string& where = "transition", SwingHeights heights = {});

double signed_distance(const LowerLegSweep::Capsule& c, const Eigen::Vector3d& p);
double signed_distance(const LowerLegSweep::Box& b, const Eigen::Vector3d& p);

// C_z by direct evaluation, exact (closed-form distances) and pruned by bounding spheres of
// runs of consecutive samples, so that the offline build can call it ~10^5 times per volume.
class SweptDistance {
 public:
  SweptDistance(const robot::Robot& robot, const wpg::Placement& step, double margin = kThesisMargin,
                double dt = 0, const std::string& where = "transition", SwingHeights heights = {});
  explicit SweptDistance(LowerLegSweep sweep, double margin = kThesisMargin);

  double margin() const { return margin_; }
  const LowerLegSweep& sweep() const { return sweep_; }
  // C_z(p) for p in the left support foot's frame (< 0 or = 0: within the margin of the legs).
  double operator()(const Eigen::Vector3d& p) const;
  double operator()(const double* p) const { return (*this)(Eigen::Vector3d(p[0], p[1], p[2])); }
  // The same for the mirrored transition of a `support` foot, p in that foot's frame.
  double value(const Eigen::Vector3d& p, Side support) const { return (*this)(to_left_frame(p, support)); }
  // The sign alone, C_z(p) <= 0, exactly (the same answer as operator()): some body within the
  // margin of p. A tree of axis-aligned boxes over the runs (each node holds the bodies of its
  // runs, in time order) is descended only where a box comes within the margin, and the first
  // body found ends the test (the planners' lower-leg test, which needs nothing but the sign,
  // §5.1.2).
  bool within_margin(const Eigen::Vector3d& p) const;
  // min over the bodies of the signed distance, without pruning (the reference of the tests).
  double brute_force(const Eigen::Vector3d& p) const;

 private:
  struct Run {  // up to kRun consecutive bodies of one kind and a sphere that holds them
    Eigen::Vector3d centre;
    double radius;
    std::uint32_t first, count;
    bool capsule;
  };
  // A node of the sign test's tree, in depth-first order: the box (padded) of the bodies of
  // runs [first, last); `next` is the node after its subtree.
  struct Node {
    Eigen::Vector3d lo, hi;
    std::uint32_t first, last, next;
  };
  static constexpr std::uint32_t kRun = 8;
  static constexpr double kBoxPad = 1e-9;  // m, added to every side of a run's box
  double run_distance(const Run& r, const Eigen::Vector3d& p) const;
  void add_nodes(const std::vector<std::array<Eigen::Vector3d, 2>>& boxes, std::uint32_t first, std::uint32_t last);
  bool run_within_margin(const Run& r, const Eigen::Vector3d& p) const;
  LowerLegSweep sweep_;
  double margin_;
  std::vector<Run> runs_;
  std::vector<Node> tree_;
};

}  // namespace footlab::planners::discrete
