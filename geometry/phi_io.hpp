#pragma once
// JSON files of the Φ conversions (docs/formats-geometry.md):
//   steps file {"model": M, "stances": [S, ...], "witnesses": [C, ...]}   (witnesses: Def. 6.2.2)
//   path file  {"model": M, "path": [C, ...], "start": S, "goal": S}
// M = {"r", "h", "foot_diameter" (rationals), "cos_bound" (rational, optional), "interior" (bool)},
// S = {"left": [x, y, θ], "right": [x, y, θ]}, C = [x, y, θ, δ]. Positions and angles are doubles
// (the double is the exact value used); r, h, d_F and cos_bound are exact rationals.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/phi.hpp"
#include "support/json.hpp"

namespace footlab::geometry {

struct ModelSpec {
  SteppingModel model;
  std::optional<Rational> cos_bound;
};

ModelSpec model_from_json(const support::JsonField& field);
support::Json model_to_json(const ModelSpec& spec);
Stance stance_from_json(const support::JsonField& field);
support::Json stance_to_json(const Stance& s);
PhiConfig config_from_json(const support::JsonField& field);
support::Json config_to_json(const PhiConfig& c);

// A steps file or a path file, told apart by its "stances" key. Checks the keys and the values'
// forms (and δ = 0 on every configuration when the model is not the interior one, Thm 6.2.1);
// whether the steps or the path are collision-free is for the conversions to certify.
struct PhiFile {
  ModelSpec spec;
  std::optional<StepPlan> steps;  // a steps file
  std::vector<PhiConfig> path;    // a path file, with its start and goal stances
  Stance start, goal;
};
PhiFile read_phi_file(const std::filesystem::path& path);

}  // namespace footlab::geometry
