#pragma once
// The scene from above (`footlab env render`): the floor, the holes, the boxes shaded by height
// (bars and cables above the floor hatched by a dashed outline and labelled with their
// clearance), the start and the goal, and a plan's footprints, left and right in two colours,
// numbered.
#include <filesystem>
#include <string>

#include "planners/scene/plan.hpp"
#include "support/figure.hpp"

namespace footlab::planners::scene {

// A box's fill: the higher its top (against the tallest box's), the darker; bars above the floor
// (bottom > 0) more transparent. The same shading in the 3D view (planners/view).
support::Color box_fill(const Box& box, double tallest);
// Draws into `figure` (so that callers can add to it).
void draw_scene(support::Scene& figure, const Scene& scene, const robot::Robot& robot);
void draw_footprints(support::Scene& figure, const std::vector<Footprint>& footprints, const robot::Robot& robot,
                     bool numbered = true);
// For long, dense plans: the soles as outlines only (left and right in their two colours), and
// every `label_every`-th footprint numbered, the last one too (0: none).
struct FootprintDrawing {
  bool filled = true;
  std::size_t label_every = 1;
  double line_width = 1.0;
};
void draw_footprints(support::Scene& figure, const std::vector<Footprint>& footprints, const robot::Robot& robot,
                     const FootprintDrawing& drawing);
// The whole picture to an SVG or PNG file.
void render_scene(const std::filesystem::path& path, const Scene& scene, const robot::Robot& robot,
                  const Plan* plan = nullptr, const std::string& title = "");

}  // namespace footlab::planners::scene
