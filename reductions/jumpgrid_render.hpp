#pragma once
// Pictures of jump instances (§2.4, Fig. 2.8): obstacles, S, G and a path. A small box is drawn
// at lattice resolution (every lattice point, blocked ones marked); a large one as its polygons
// with zoomed insets around S and G at lattice resolution.
#include <filesystem>
#include <string>
#include <vector>

#include "reductions/jumpgrid_instance.hpp"

namespace footlab::reductions {

struct JumpRenderInset {
  LatticePoint center;
  std::int64_t half = 10;  // the window is center +- half on both axes, at lattice resolution
  std::string label;
};

struct JumpRenderOptions {
  std::vector<LatticePoint> path;  // drawn if not empty
  std::string title;
  int width = 900;
  // Boxes with at most this many points on each side get every lattice point drawn.
  std::int64_t lattice_side_limit = 120;
  // Zoomed windows drawn when the box is too large for lattice resolution; default: S and G.
  std::vector<JumpRenderInset> insets;
};

void render_jump_instance(const JumpInstance& instance, const JumpRenderOptions& options,
                          const std::filesystem::path& out);

}  // namespace footlab::reductions
