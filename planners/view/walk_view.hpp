#pragma once
// One call from a motion to its 3D view: the glTF (gltf.hpp), the page that plays it (page.hpp)
// and, for reports, a still image (still.hpp).
#include <filesystem>
#include <string>
#include <vector>

#include "planners/view/meshes.hpp"
#include "support/claim.hpp"

namespace footlab::planners::view {

struct WalkView {
  const scene::Scene* scene = nullptr;  // floor, holes, boxes (none: the robot and traces alone)
  std::vector<scene::Footprint> footprints;  // a plan's
  std::vector<SceneEpoch> epochs;       // boxes that change while the robot walks (replanning)
  std::string title = "footlab view", caption;
};

// Writes WALK.html, the .glb and the still image (PNG or SVG, at the highest swing), each when
// its path is not empty. All are written only once all are built, each atomically.
void write_walk_view(const std::filesystem::path& html, const std::filesystem::path& glb, const robot::Robot& robot,
                     const Motion& motion, const WalkView& view, const std::filesystem::path& still = {});

// A claim's artifacts: <stem>.html in ctx.dir (the motion thinned to 20 ms, for the report's size)
// and the still <stem>.png at the highest swing (shown in the report, the page linked). Returns
// their names, the still first.
std::vector<std::string> walk_view_artifacts(const support::ClaimContext& ctx, const std::string& stem,
                                             const robot::Robot& robot, const Motion& motion, const WalkView& view);

}  // namespace footlab::planners::view
