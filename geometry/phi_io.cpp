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

}  // namespace footlab::geometry
