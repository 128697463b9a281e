#pragma once
// Validity of a configuration Φ(x, y, θ, δ) (§6.7.1): the upper box, centred at Φ's centre with
// Φ's orientation, lies over the floor (inside its bounds) and meets no box taller than h_m (FCL);
// and the strong test of the lower boxes:
// Φ_L(δ) and Φ_R(δ) each hold a lower-box pose (a foot pose of the part, its yaw within the
// tolerance of θ) whose box is free of every box and hole and inside the floor. The free pose is
// searched among the last few free poses found (the cache of §6.8), then at the part's deepest
// point, then along whole lines of the part (rows parallel to its chord, at 5 yaws: the free
// stretches of a line are computed exactly, sliding_rect.hpp). Obstacles are grown by `margin`.
// Phase 2 draws its candidate poses from a fixed low-discrepancy set of the part (candidates()).
//
// Thread-safe (OMPL's PRM checks from two threads): the cache is behind a mutex.
#include <atomic>
#include <deque>
#include <memory>
#include <mutex>
#include <optional>
#include <vector>

#include "planners/continuous/model.hpp"
#include "planners/continuous/obstacles.hpp"
#include "planners/continuous/sliding_rect.hpp"

namespace footlab::planners::continuous {

using geometry::FootPose;
using geometry::Part;
using geometry::PhiConfig;

struct ValidityOptions {
  double margin = 0;
  int samples = 48;       // candidate poses per part (phase 2's, candidates())
  int rows = 3;           // lines of each part the checker searches whole, at 5 yaws each
  int cache_size = 4;     // free poses remembered per part (0: no cache)
};

struct Verdict {
  bool valid = false, upper_free = false;
  std::optional<FootPose> left, right;  // the free lower-box poses found (the certificate)
};

struct ValidityStats {
  std::size_t checks = 0, cache_hits = 0, sampled = 0;
};

class Validity {
 public:
  Validity(const ContinuousModel& model, const Obstacles& obstacles, const ValidityOptions& options);
  ~Validity();

  bool valid(const PhiConfig& config) const { return check(config).valid; }
  Verdict check(const PhiConfig& config) const;
  // The upper box (grown by the margin) inside the floor's bounds and free of the tall boxes.
  bool upper_box_free(const PhiConfig& config) const;
  bool lower_box_free(const FootPose& foot) const;
  // The pose is one of the part's: position in Φ_L(δ) / Φ_R(δ), |yaw - θ| <= tolerance.
  bool pose_in_part(const PhiConfig& config, Part part, const FootPose& foot) const;
  // The candidate poses of the part, best first (the first is the part's deepest point).
  std::vector<FootPose> candidates(const PhiConfig& config, Part part) const;
  // The lower box's floor rectangle for a foot pose, grown by the margin.
  Rect lower_rect(const FootPose& foot) const;

  const ContinuousModel& model() const { return model_; }
  const Obstacles& obstacles() const { return obstacles_; }
  const ValidityOptions& options() const { return options_; }
  ValidityStats stats() const;
  void clear_cache();

 private:
  std::optional<FootPose> free_pose(const PhiConfig& config, Part part) const;
  // lower_box_free for a foot at p with the direction (cos yaw, sin yaw) already known.
  bool lower_box_free(Vec2 p, Vec2 dir) const;
  // A free pose on one of the part's rows, if any.
  std::optional<FootPose> free_pose_on_rows(const PhiConfig& config, Vec2 phi_dir, Part part) const;
  // Candidate i of the part: its pose, and its direction from Φ's (cos θ, sin θ) without trigonometry.
  FootPose candidate(const PhiConfig& config, Vec2 phi_dir, Part part, std::size_t i, Vec2& dir) const;

  ContinuousModel model_;
  Obstacles obstacles_;
  ValidityOptions options_;
  std::vector<Vec2> unit_left_;   // candidates of Φ_L for Φ at the origin, θ = 0, δ = 0
  std::vector<double> yaw_offsets_;
  std::vector<Vec2> offset_dirs_;       // (cos, sin) of the yaw offsets
  std::vector<double> row_y_, row_half_;  // the rows of Φ_L at δ = 0: distance from Φ's axis, half length
  std::vector<double> row_yaw_offsets_;
  std::vector<Vec2> row_offset_dirs_;
  std::vector<ConvexPolygon> low_polygons_;  // the low boxes' footprints and the holes' hulls
  std::vector<OrientedRect> low_rects_;  // footprints of the boxes that reach below h_m
  std::vector<double> low_reach_;        // their half diagonals
  double lower_reach_ = 0;               // the lower box's half diagonal, grown by the margin
  struct Fcl;
  std::unique_ptr<Fcl> fcl_;
  mutable std::mutex mutex_;
  mutable std::deque<FootPose> cache_[2];
  mutable std::atomic<std::size_t> checks_{0}, cache_hits_{0}, sampled_{0};
};

// Halton's low-discrepancy sequence in base b (b prime), index i >= 1.
double halton(std::size_t i, unsigned base);

}  // namespace footlab::planners::continuous
