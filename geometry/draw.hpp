#pragma once
// Figures of Chapter 6 drawn with support::Scene: flea plans (Fig. 6.2), Φ and its parts
// (Figs. 6.5, 6.11), step sequences with circular feet (Fig. 6.3) and Φ paths (Figs. 6.7, 6.10).
#include <filesystem>

#include "geometry/environment.hpp"
#include "geometry/flea.hpp"
#include "support/figure.hpp"

namespace footlab::geometry {

// Obstacles in grey with their CGAL-computed shrunk obstacles (segments and arcs) on top.
void draw_obstacles(support::Scene& scene, const Environment& env, const Rational* shrink_radius);

// Fig. 6.2: obstacles, shrunk obstacles, the shortest weakly collision-free disk path, a few
// disks along it, and the flea's jumps.
void draw_flea_plan(const Environment& env, const FleaPlan& plan, const std::filesystem::path& file,
                    const std::string& title);

}  // namespace footlab::geometry
