#pragma once
// The support polygon of a state: the convex hull of the soles of the feet that are on the
// ground (z = 0), each a foot_length x foot_width rectangle centred at the foot's frame; and
// the ZMP's signed distance to its boundary (positive inside).
#include <vector>

#include "planners/wpg/sequence.hpp"

namespace footlab::planners::wpg {

// Corners of the support polygon, counter-clockwise (empty when no foot is on the ground).
std::vector<Eigen::Vector2d> support_polygon(const robot::Robot& robot, const State& s);
// Signed distance of p to the boundary of the convex polygon (counter-clockwise corners):
// positive inside, negative outside; -infinity for an empty polygon.
double signed_distance_inside(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& p);
double zmp_support_margin(const robot::Robot& robot, const State& s);

struct SupportMargin {
  double min_margin = 0;  // the smallest zmp_support_margin (m)
  double at = 0;          // where (s)
};
// On the grid of multiples of the gait's sample_dt in [t_begin, t_end] (t_end < 0: the
// duration), and at t_end.
SupportMargin min_zmp_support_margin(const robot::Robot& robot, const Sequence& seq, double t_begin = 0,
                                     double t_end = -1);

}  // namespace footlab::planners::wpg
