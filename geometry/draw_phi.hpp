#pragma once
// Figures of §6.2–6.5: Φ and its parts (Figs. 6.5, 6.11), circular feet and step sequences
// (Fig. 6.3), Φ paths with their configurations (Figs. 6.7, 6.10).
#include <filesystem>
#include <string>

#include "geometry/environment.hpp"
#include "geometry/phi.hpp"
#include "support/figure.hpp"

namespace footlab::geometry {

void draw_phi(support::Scene& scene, const PhiParams& params, const PhiConfig& config, double opacity);
void draw_stances(support::Scene& scene, const PhiParams& params, const std::vector<Stance>& stances);

// Φ at δ = 0 and its homotheties for the given δ values, side by side (Figs. 6.5, 6.11).
void save_phi_shape_figure(const PhiParams& params, const std::vector<double>& deltas,
                           const std::filesystem::path& file);
// Obstacles, the configurations of a Φ path (every `stride`-th drawn), and the footsteps.
void save_phi_plan_figure(const Environment& env, const PhiParams& params, const std::vector<PhiConfig>& configs,
                          std::size_t stride, const std::vector<Stance>& stances, const std::filesystem::path& file,
                          const std::string& title);

}  // namespace footlab::geometry
