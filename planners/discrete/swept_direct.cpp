#include "planners/discrete/swept_direct.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "planners/robot/body.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/sampling.hpp"
#include "planners/wpg/sequence.hpp"
#include "support/error.hpp"

namespace footlab::planners::discrete {

std::array<Eigen::Vector3d, 2> LowerLegSweep::bounds() const {
  const double inf = std::numeric_limits<double>::infinity();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(inf), hi = -lo;
  for (const Capsule& c : shins) {
    lo = lo.cwiseMin(c.a.cwiseMin(c.b) - Eigen::Vector3d::Constant(c.radius));
    hi = hi.cwiseMax(c.a.cwiseMax(c.b) + Eigen::Vector3d::Constant(c.radius));
  }
  for (const Box& b : feet) {
    const Eigen::Vector3d extent = b.R.cwiseAbs() * b.half;  // half extents along the world axes
    lo = lo.cwiseMin(b.centre - extent);
    hi = hi.cwiseMax(b.centre + extent);
  }
  return {lo, hi};
}

LowerLegSweep sweep_lower_legs(const robot::Robot& robot, const wpg::Placement& step, Side support, double dt,
                               const std::string& where, SwingHeights heights) {
  if (dt <= 0) dt = robot.gait.sample_dt;
  const wpg::Sequence walk = wpg::make_walk(robot, support, {step}, wpg::BoundarySolve::at_rest,
                                            {heights.down > 0 ? heights.down : robot.gait.via_z,
                                             heights.up > 0 ? heights.up : robot.gait.via_z});
  const std::vector<wpg::Sample> samples = wpg::sample(robot, walk, dt);
  for (const wpg::Sample& s : samples)
    if (!s.reachable)
      throw InputError(where, "the legs cannot reach the feet at t = " + std::to_string(s.t) + " s of the transition");
  const std::vector<robot::BodyFrames> frames = wpg::body_frames(robot, samples);
  LowerLegSweep out;
  out.samples = samples.size();
  out.dt = dt;
  const robot::Capsule& shin = robot.shin_capsule;
  const robot::Box& foot = robot.foot_box;
  // Bodies of one link stay together, in time order, so that runs of consecutive bodies are
  // compact; a foot at rest (the support foot) is stored once per stretch of rest.
  for (int link : {robot::right_shin, robot::left_shin})
    for (const robot::BodyFrames& f : frames) {
      const robot::Pose& P = f.link[link];
      out.shins.push_back({P.apply({0, 0, -shin.from}), P.apply({0, 0, -shin.to}), shin.radius});
    }
  for (int link : {robot::right_foot, robot::left_foot}) {
    bool first = true;
    for (const robot::BodyFrames& f : frames) {
      const robot::Pose& P = f.link[link];
      LowerLegSweep::Box b{P.apply(foot.centre), P.R, foot.size / 2};
      if (!first && b.centre == out.feet.back().centre && b.R == out.feet.back().R) continue;
      out.feet.push_back(b);
      first = false;
    }
  }
  return out;
}

double signed_distance(const LowerLegSweep::Capsule& c, const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = c.b - c.a, ap = p - c.a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0 ? std::clamp(ap.dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (ap - t * ab).norm() - c.radius;
}

double signed_distance(const LowerLegSweep::Box& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (b.R.transpose() * (p - b.centre)).cwiseAbs() - b.half;
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

SweptDistance::SweptDistance(const robot::Robot& robot, const wpg::Placement& step, double margin, double dt,
                             const std::string& where, SwingHeights heights)
    : SweptDistance(sweep_lower_legs(robot, step, Side::left, dt, where, heights), margin) {}

SweptDistance::SweptDistance(LowerLegSweep sweep, double margin) : sweep_(std::move(sweep)), margin_(margin) {
  ensure(!sweep_.shins.empty() || !sweep_.feet.empty(), "swept distance: no body");
  // One bounding sphere per run: the centre of the run's bounding box, the radius the largest
  // distance from it to a body (segment ends plus radius; box corners).
  std::vector<std::array<Eigen::Vector3d, 2>> boxes;  // per run, for the sign test's tree
  auto add_runs = [&](std::size_t count, bool capsule) {
    for (std::uint32_t first = 0; first < count; first += kRun) {
      const std::uint32_t n = std::min<std::uint32_t>(kRun, static_cast<std::uint32_t>(count) - first);
      std::vector<Eigen::Vector3d> pts;
      std::vector<double> pad;
      for (std::uint32_t i = first; i < first + n; ++i) {
        if (capsule) {
          const auto& c = sweep_.shins[i];
          pts.insert(pts.end(), {c.a, c.b});
          pad.insert(pad.end(), {c.radius, c.radius});
        } else {
          const auto& b = sweep_.feet[i];
          for (int k = 0; k < 8; ++k) {
            const Eigen::Vector3d s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
            pts.push_back(b.centre + b.R * s.cwiseProduct(b.half));
            pad.push_back(0);
          }
        }
      }
      Eigen::Vector3d lo = pts[0], hi = pts[0];
      for (const auto& q : pts) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
      const Eigen::Vector3d centre = (lo + hi) / 2;
      double radius = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) radius = std::max(radius, (pts[k] - centre).norm() + pad[k]);
      runs_.push_back({centre, radius * (1 + 1e-12) + 1e-12, first, n, capsule});
      // The run's box: its points grown by their pads, then by kBoxPad.
      Eigen::Vector3d blo = pts[0], bhi = pts[0];
      for (std::size_t k = 0; k < pts.size(); ++k) {
        blo = blo.cwiseMin(pts[k] - Eigen::Vector3d::Constant(pad[k]));
        bhi = bhi.cwiseMax(pts[k] + Eigen::Vector3d::Constant(pad[k]));
      }
      boxes.push_back({blo - Eigen::Vector3d::Constant(kBoxPad), bhi + Eigen::Vector3d::Constant(kBoxPad)});
    }
  };
  add_runs(sweep_.shins.size(), true);
  add_runs(sweep_.feet.size(), false);
  add_nodes(boxes, 0, static_cast<std::uint32_t>(runs_.size()));
}

void SweptDistance::add_nodes(const std::vector<std::array<Eigen::Vector3d, 2>>& boxes, std::uint32_t first,
                              std::uint32_t last) {
  const std::size_t self = tree_.size();
  Node n{boxes[first][0], boxes[first][1], first, last, 0};
  for (std::uint32_t r = first + 1; r < last; ++r) n.lo = n.lo.cwiseMin(boxes[r][0]), n.hi = n.hi.cwiseMax(boxes[r][1]);
  tree_.push_back(n);
  if (last - first > 1) {
    const std::uint32_t mid = first + (last - first) / 2;
    add_nodes(boxes, first, mid);
    add_nodes(boxes, mid, last);
  }
  tree_[self].next = static_cast<std::uint32_t>(tree_.size());
}

double SweptDistance::run_distance(const Run& r, const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  if (r.capsule)
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) best = std::min(best, signed_distance(sweep_.shins[i], p));
  else
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i) best = std::min(best, signed_distance(sweep_.feet[i], p));
  return best;
}

double SweptDistance::operator()(const Eigen::Vector3d& p) const {
  // Every body of a run lies in its sphere, so its signed distance is at least |p - c| - R; the
  // nearest run by that bound is evaluated first, then only the runs whose bound is below the
  // best distance found. The result is the exact minimum (the same as brute_force).
  thread_local std::vector<double> bound;
  bound.resize(runs_.size());
  std::size_t nearest = 0;
  for (std::size_t r = 0; r < runs_.size(); ++r) {
    bound[r] = (p - runs_[r].centre).norm() - runs_[r].radius;
    if (bound[r] < bound[nearest]) nearest = r;
  }
  double best = run_distance(runs_[nearest], p);
  for (std::size_t r = 0; r < runs_.size(); ++r)
    if (r != nearest && bound[r] < best) best = std::min(best, run_distance(runs_[r], p));
  return best - margin_;
}

bool SweptDistance::run_within_margin(const Run& r, const Eigen::Vector3d& p) const {
  if (r.capsule) {
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i)
      if (signed_distance(sweep_.shins[i], p) <= margin_) return true;
  } else {
    for (std::uint32_t i = r.first; i < r.first + r.count; ++i)
      if (signed_distance(sweep_.feet[i], p) <= margin_) return true;
  }
  return false;
}

bool SweptDistance::within_margin(const Eigen::Vector3d& p) const {
  // min_body d - margin <= 0 (operator()) holds iff some body has d <= margin (the subtraction of
  // two doubles keeps the sign of their difference). A node is skipped when its box is farther
  // than the margin: its bodies lie in the box shrunk by kBoxPad, so they are at least kBoxPad
  // farther, far more than the rounding of the distances (~1e-16 m here); with a margin <= 0, a
  // skipped box does not contain p, and a body it holds is at a distance > 0 >= margin.
  const double m = std::max(margin_, 0.0), m2 = m * m;
  for (std::uint32_t i = 0; i < tree_.size();) {
    const Node& n = tree_[i];
    if ((n.lo - p).cwiseMax(p - n.hi).cwiseMax(0.0).squaredNorm() > m2) {
      i = n.next;
    } else if (n.last - n.first > 1) {
      ++i;  // into the subtree
    } else {
      if (run_within_margin(runs_[n.first], p)) return true;
      i = n.next;
    }
  }
  return false;
}

double SweptDistance::brute_force(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& c : sweep_.shins) best = std::min(best, signed_distance(c, p));
  for (const auto& b : sweep_.feet) best = std::min(best, signed_distance(b, p));
  return best - margin_;
}

}  // namespace footlab::planners::discrete
