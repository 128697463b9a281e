#include "geometry/phi_io.hpp"

#include <cmath>

namespace footlab::geometry {

namespace {
double number(const support::JsonField& f) { return f.as_double(); }
FootPose pose_from_json(const support::JsonField& f) {
  f.expect_array(3);
  if (f.size() != 3) f.fail("a foot is [x, y, θ]");
  return {{number(f[0]), number(f[1])}, number(f[2])};
}
support::Json pose_json(const FootPose& p) { return support::Json::array({p.p.x, p.p.y, p.theta}); }
}  // namespace

ModelSpec model_from_json(const support::JsonField& field) {
  field.expect_object();
  field.expect_keys({"r", "h", "foot_diameter", "cos_bound", "interior"});
  ModelSpec spec;
  auto& p = spec.model.params;
  p.r = rational_from_json(field["r"]);
  p.h = rational_from_json(field["h"]);
  p.foot_diameter = rational_from_json(field["foot_diameter"]);
  if (p.r <= 0) field["r"].fail("must be positive");
  if (p.h <= 0 || p.h >= p.r) field["h"].fail("must satisfy 0 < h < r");
  if (p.foot_diameter <= 0) field["foot_diameter"].fail("must be positive");
  if (auto c = field.find("cos_bound")) {
    Rational k = rational_from_json(*c);
    if (k < 0 || k >= 1) c->fail("must lie in [0, 1) (the μ-property needs a positive angle)");
    spec.cos_bound = k;
    spec.model.constraints.push_back(relative_orientation_at_most(k));
  }
  if (auto i = field.find("interior")) spec.model.interior = i->as_bool();
  return spec;
}

support::Json model_to_json(const ModelSpec& spec) {
  const auto& p = spec.model.params;
  support::Json j = {{"r", to_string(p.r)}, {"h", to_string(p.h)}, {"foot_diameter", to_string(p.foot_diameter)},
                     {"interior", spec.model.interior}};
  if (spec.cos_bound) j["cos_bound"] = to_string(*spec.cos_bound);
  return j;
}

Stance stance_from_json(const support::JsonField& field) {
  field.expect_object();
  field.expect_keys({"left", "right"});
  return {pose_from_json(field["left"]), pose_from_json(field["right"])};
}

support::Json stance_to_json(const Stance& s) { return {{"left", pose_json(s.left)}, {"right", pose_json(s.right)}}; }

PhiConfig config_from_json(const support::JsonField& field) {
  field.expect_array(4);
  if (field.size() != 4) field.fail("a configuration of Φ is [x, y, θ, δ]");
  PhiConfig c{{number(field[0]), number(field[1])}, number(field[2]), number(field[3])};
  if (!(std::abs(c.delta) < 1)) field[3].fail("δ must lie in (-1, 1)");
  return c;
}

support::Json config_to_json(const PhiConfig& c) { return support::Json::array({c.c.x, c.c.y, c.theta, c.delta}); }

PhiFile read_phi_file(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, path.string());
  root.expect_object();
  PhiFile file;
  file.spec = model_from_json(root["model"]);
  if (root.has("stances")) {
    root.expect_keys({"model", "stances", "witnesses", "seed"});
    StepPlan plan;
    const auto st = root["stances"];
    for (size_t i = 0; i < st.expect_array(2); ++i) plan.stances.push_back(stance_from_json(st[i]));
    if (auto w = root.find("witnesses"))
      for (size_t i = 0; i < w->expect_array(); ++i) plan.witnesses.push_back(config_from_json((*w)[i]));
    file.steps = std::move(plan);
    return file;
  }
  root.expect_keys({"model", "path", "start", "goal", "seed"});
  const auto p = root["path"];
  for (size_t i = 0; i < p.expect_array(1); ++i) file.path.push_back(config_from_json(p[i]));
  if (!file.spec.model.interior)
    for (size_t i = 0; i < file.path.size(); ++i)
      if (file.path[i].delta != 0) p[i][3].fail("Thm 6.2.1 (interior false) uses Φ without homothety: δ must be 0");
  file.start = stance_from_json(root["start"]);
  file.goal = stance_from_json(root["goal"]);
  return file;
}

}  // namespace footlab::geometry
