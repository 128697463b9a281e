#pragma once
// The reference-lattice view of a 3-SAT jump instance (docs/reduction-3sat.md): the points of
// S + 4Z^2 drawn with time t = X + Z across and position u = X - Z up, around one lane, so the
// sieves show as columns of blocked points with the open slots as gaps, and a reference path as
// a walker that moves one step up or down per jump.
#include <filesystem>
#include <string>
#include <vector>

#include "reductions/jumpgrid_instance.hpp"
#include "reductions/sat3_cnf.hpp"

namespace footlab::reductions {

struct SieveViewOptions {
  std::int64_t lanes_around = 1;  // lanes drawn on each side of the centre lane
  std::string title;
  int width = 1000;
};

// Centre lane: the lane of `path` if it decodes, else lane 0.
void render_sieve_view(const JumpInstance& instance, const Cnf3& formula, const std::vector<LatticePoint>& path,
                       const SieveViewOptions& options, const std::filesystem::path& out);

}  // namespace footlab::reductions
