#include "planners/continuous/goal.hpp"

#include <cmath>

namespace footlab::planners::continuous {

namespace {
Part part_of(robot::Side side) { return side == robot::Side::left ? Part::left : Part::right; }
// Φ's centre for a point p of `part` at the part's local position u (Φ_L frame, mirrored for Φ_R).
PhiConfig config_holding(Vec2 p, double theta, Part part, Vec2 u) {
  const Vec2 local{u.x, part == Part::left ? u.y : -u.y};
  return {p - rotate(local, theta), theta, 0};
}
}  // namespace

std::optional<PhiConfig> start_config(const Validity& validity, const FootPose& support, robot::Side side) {
  const ContinuousModel& m = validity.model();
  const double r2 = m.phi.r / 2, h2 = m.phi.h / 2, mid = (r2 + h2) / 2, half = (r2 - h2) / 2;
  const Part part = part_of(side);
  for (const Vec2 u : {Vec2{0, mid}, Vec2{0, mid + half / 2}, Vec2{0, mid - half / 2}, Vec2{half, mid}, Vec2{-half, mid}}) {
    const PhiConfig c = config_holding(support.p, support.theta, part, u);
    if (validity.valid(c)) return c;
  }
  return std::nullopt;
}

PhiConfig goal_config(const ContinuousModel& m, const GoalDisk& goal, Part part, double theta) {
  return config_holding(goal.centre, theta, part, {0, (m.phi.r / 2 + m.phi.h / 2) / 2});
}

std::optional<GoalFoot> goal_foot(const Validity& validity, const PhiConfig& c, const GoalDisk& goal) {
  for (Part part : {Part::left, Part::right})
    for (std::size_t i = 0; i < 16; ++i) {
      // i = 0: the centre; then Halton points of the disk (polar with sqrt for uniformity).
      const double rho = i == 0 ? 0 : goal.radius * std::sqrt(halton(i, 2)), phi = 2 * M_PI * halton(i, 3);
      const FootPose f{goal.centre + Vec2{rho * std::cos(phi), rho * std::sin(phi)}, c.theta};
      if (validity.pose_in_part(c, part, f) && validity.lower_box_free(f)) return GoalFoot{part, f};
    }
  return std::nullopt;
}

}  // namespace footlab::planners::continuous
