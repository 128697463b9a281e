#pragma once
// PLAN.json (docs/formats-scene.md): the answer of a footstep planner. "steps" with
// "first_support" is a STEPS.json for `footlab wpg sequence`; footprints[0] is the start's
// support foot and footprints[k + 1] = successor(footprints[k], steps[k]). "found": false (not
// found within the budget) is an answer, not an error. Steps of a plan with high swings carry
// their swing's via-point height as a fourth number, and "final_swing_height" the last rise's.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "planners/scene/scene.hpp"
#include "support/json.hpp"

namespace footlab::planners::scene {

struct Plan {
  bool found = false;
  std::string planner;
  std::uint64_t seed = 0;
  double time_s = 0;
  std::uint64_t collision_checks = 0;  // transitions checked against the scene
  std::uint64_t tree_nodes = 0;        // states the search stored
  Side first_support = Side::left;
  std::vector<Step> steps;
  std::vector<Footprint> footprints;   // steps.size() + 1 of them
  // The via-point height the last swing rises to (the posture the walk ends in; 0: via_z).
  double final_swing_height = 0;
  std::optional<double> cost;          // none when not found
  // The first plan the planner had (anytime planners improve it): its steps, when (s), and the
  // collision checks made until then; none when not found.
  std::optional<std::size_t> steps_first;
  std::optional<double> time_first_s;
  std::optional<std::uint64_t> checks_first;
  // Transitions the exact check of the candidate plans checked, and rejected (the fast tests,
  // the swept volumes, had let them through).
  std::uint64_t exact_checks = 0, exact_rejections = 0;
};

// Footprints from the start by successor(); the plan's own footprints must agree with them.
std::vector<Footprint> footprints_of(const Footprint& start, const std::vector<Step>& steps);

// How far the plan's feet turn: the sum of |theta| of its steps (degrees; each landing's turn from
// its support foot, docs/discrete.md "Straightening").
double total_turn_deg(const Plan& plan);

support::Json plan_to_json(const Plan& plan);
// Reads and checks a plan: the fields above, feet alternating from first_support, and every
// footprint within 1e-6 m and 1e-6 degree of successor() of the previous one (the file holds
// rounded decimals).
Plan plan_from_json(const support::Json& json, const std::string& where);
Plan read_plan(const std::filesystem::path& path);
void write_plan(const std::filesystem::path& path, const Plan& plan);

}  // namespace footlab::planners::scene
