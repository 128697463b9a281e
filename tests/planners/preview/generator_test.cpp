#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "planners/preview/generator.hpp"
#include "planners/preview/trajectory_io.hpp"

namespace footlab::planners::preview {
namespace {

const robot::Robot& R() { return robot::default_robot(); }

std::vector<Placement> ten_steps() {
  constexpr double deg = 3.14159265358979323846 / 180;
  return {{0.2, 0.19, 0},        {0.2, -0.19, 0},       {0.2, 0.19, 0},  {0.2, -0.19, 0},  {0.2, 0.19, 5 * deg},
          {0.2, -0.19, 5 * deg}, {0.2, 0.19, 5 * deg}, {0.2, -0.19, 0}, {0.15, 0.19, 0}, {0.0, -0.19, 0}};
}

// Is p inside the convex hull of `pts` (closed)? Gift wrapping, then a sign test per edge.
bool in_hull(std::vector<Eigen::Vector2d> pts, const Eigen::Vector2d& p) {
  std::sort(pts.begin(), pts.end(), [](auto& a, auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
  };
  std::vector<Eigen::Vector2d> h(2 * pts.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    while (k >= 2 && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
    while (k >= t && cross(h[k - 2], h[k - 1], pts[i]) <= 0) --k;
    h[k++] = pts[i];
  }
  for (std::size_t i = 0; i + 1 < k; ++i)
    if (cross(h[i], h[i + 1], p) < 0) return false;
  return true;
}

std::vector<Eigen::Vector2d> sole_corners(const Eigen::Vector4d& f) {
  const double L = R().legs.foot_length / 2, W = R().legs.foot_width / 2, c = std::cos(f[3]), s = std::sin(f[3]);
  std::vector<Eigen::Vector2d> out;
  for (double a : {-L, L})
    for (double b : {-W, W}) out.push_back({f[0] + c * a - s * b, f[1] + s * a + c * b});
  return out;
}

TEST(PreviewGenerator, TenStepWalkTracksTheReferenceInsideTheSupportPolygon) {
  const PreviewGenerator gen(R());
  const PreviewWalk w = gen.generate(plan_from_steps(R(), Side::right, ten_steps()));
  ASSERT_TRUE(w.all_reachable);
  // Stated tolerance: |p - p_ref| <= 2 cm at every tick (the lag behind the 0.1 s double-support
  // ramps, which the ZMP anticipates), 5 mm RMS, and 2 mm in the middle third of single support.
  const TrackingError e = tracking_error(w);
  EXPECT_LT(e.max, 0.02);
  EXPECT_LT(e.rms, 0.005);
  std::size_t single = 0;
  for (std::size_t k = 0; k < w.samples.size(); ++k) {
    const wpg::Sample& s = w.samples[k];
    const Phase& ph = w.timeline.at(s.t);
    const Eigen::Vector4d& stance = s.state.foot[static_cast<int>(ph.support)];
    const Eigen::Vector4d& swing = s.state.foot[static_cast<int>(robot::other(ph.support))];
    std::vector<Eigen::Vector2d> polygon = sole_corners(stance);
    if (swing[2] == 0) {
      const auto more = sole_corners(swing);
      polygon.insert(polygon.end(), more.begin(), more.end());
    } else {
      ++single;
    }
    EXPECT_TRUE(in_hull(polygon, s.state.zmp)) << "t = " << s.t;
    const double third = (ph.end - ph.begin) / 3;
    if (ph.single_support && s.t >= ph.begin + third && s.t <= ph.end - third) {
      EXPECT_LT((s.state.zmp - w.zmp_reference[k]).norm(), 2e-3) << s.t;
    }
    // The foot moves horizontally only in the air (lifts before it moves, never slides).
    if (swing[2] == 0) {
      EXPECT_EQ(s.state.foot_velocity[static_cast<int>(robot::other(ph.support))].head<2>().norm(), 0.0);
    }
  }
  EXPECT_GT(single, 10 * 100u);  // 10 single-support phases of 140 ticks
  // At rest at both ends, the CoM over the middle of the feet.
  EXPECT_EQ(w.samples.front().state.com_velocity.norm(), 0.0);
  EXPECT_LT(w.samples.back().state.com_velocity.norm(), 2e-3);
  const wpg::State& last = w.samples.back().state;
  EXPECT_LT((last.com - 0.5 * (last.foot[0].head<2>() + last.foot[1].head<2>())).norm(), 1e-3);
}

TEST(PreviewGenerator, ReferenceHoldsInSingleSupportAndShiftsInDoubleSupport) {
  const Timeline tl = make_timeline(plan_from_steps(R(), Side::left, {{0.2, -0.19, 0}, {0.2, 0.19, 0}}), {});
  // left support at the origin, right foot at (0, -0.19); steps land at (0.2, -0.19), (0.4, 0)
  ASSERT_EQ(tl.phases.size(), 7u);  // hold, shift, single, shift, single, shift to the middle, hold
  EXPECT_EQ(tl.zmp_reference(0.0), Eigen::Vector2d(0, -0.095));
  const Phase& first = tl.phases[2];
  EXPECT_TRUE(first.single_support);
  EXPECT_EQ(tl.zmp_reference(0.5 * (first.begin + first.end)), Eigen::Vector2d(0, 0));
  const Phase& shift = tl.phases[3];
  EXPECT_NEAR((tl.zmp_reference(0.5 * (shift.begin + shift.end)) - Eigen::Vector2d(0.1, -0.095)).norm(), 0, 1e-12);
  EXPECT_NEAR((tl.zmp_reference(tl.duration()) - Eigen::Vector2d(0.3, -0.095)).norm(), 0, 1e-12);
}

}  // namespace
}  // namespace footlab::planners::preview
