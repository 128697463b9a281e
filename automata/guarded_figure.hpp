#pragma once
// A picture in the spirit of Fig. 2.6: for each guarded state (a posture of the robot), the
// configurations of a window [-r, r]^2 its guard forbids, drawn as obstacles side by side.
#include <filesystem>

#include "automata/guarded.hpp"

namespace footlab::automata {

// The guarded machine of Fig. 2.6: states p0, p1, p2 with phi_p0 = (x=0 & y=0),
// phi_p1 = (x!=0 & y!=0), phi_p2 = (x=0).
Machine fig_2_6_machine();

void draw_guard_obstacles(const Machine& machine, const Guards& guards, int radius, const std::filesystem::path& path);

}  // namespace footlab::automata
