#pragma once
// Claim hrp2-as-2cm: the robot's own transition model (§5.1.1, MODEL.json of `wpg transitions`)
// through the conversion of §2.1 (automata/stepping_model.hpp) at 5, 2.5 and 1 cm: the machine's
// size, the U-turn property (Def. 2.2.4), universal reachability (Thm 2.2.2, App. A) with their
// certificates replayed, and on the free floor the exact engine against A* on the same lattice
// and against the planners' A* on the robot's real transitions.
//
// The automata module may not include the planners' headers (ARCHITECTURE.md), so the two
// things that need them come in as functions, wired by experiments/catalog.cpp: the model
// (computed by planners/wpg) and the planners' A* on an empty floor (planners/discrete).
#include <functional>
#include <string>
#include <vector>

#include "support/claim.hpp"

namespace footlab::automata {

// A goal disk for the support foot's centre (metres), as the planners' scenes have.
struct FloorQuery {
  double x = 0, y = 0, radius = 0;
};
struct FloorPlan {
  bool found = false;
  std::string status;
  std::size_t steps = 0;
  double seconds = 0;
  double end_x = 0, end_y = 0;  // the last support foot's centre
};

struct Hrp2Sources {
  // MODEL.json of `footlab wpg transitions` (the default robot and grid).
  std::function<support::Json(const support::ClaimContext&)> model;
  // The planners' A* from the left foot at the origin facing x, on an empty floor, on the
  // model's real transitions, one plan per query (in order), within an expansion budget.
  std::function<std::vector<FloorPlan>(const support::ClaimContext&, const support::Json& model,
                                       const std::vector<FloorQuery>&)>
      plan;
};

support::Claim hrp2_as_2cm_claim(Hrp2Sources sources);

}  // namespace footlab::automata
