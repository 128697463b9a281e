#pragma once
// Pictures of swept volumes like Fig. 5.3: for each chosen transition, its zero-level mesh seen
// from above, from the side and from the front (orthographic, shaded, painter's algorithm), with
// the floor and the support and landing footprints. SVG or PNG by the file's extension.
#include <filesystem>
#include <vector>

#include "planners/discrete/swept_volume.hpp"

namespace footlab::planners::discrete {

// `meshes[k]` is the zero level of transition `transitions[k]` of `volumes` (left support).
void render_swept_volumes(const SweptVolumes& volumes, const std::vector<std::size_t>& transitions,
                          const std::vector<approx::Mesh>& meshes, const robot::Robot& robot,
                          const std::filesystem::path& figure);

}  // namespace footlab::planners::discrete
