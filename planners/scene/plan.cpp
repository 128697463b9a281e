#include "planners/scene/plan.hpp"

#include <cmath>

#include "support/files.hpp"

namespace footlab::planners::scene {

std::vector<Footprint> footprints_of(const Footprint& start, const std::vector<Step>& steps) {
  std::vector<Footprint> out{start};
  for (const Step& s : steps) out.push_back(successor(out.back(), s));
  return out;
}

double total_turn_deg(const Plan& plan) {
  double sum = 0;
  for (const Step& s : plan.steps) sum += std::abs(s.theta_deg);
  return sum;
}

support::Json plan_to_json(const Plan& plan) {
  support::Json steps = support::Json::array(), footprints = support::Json::array();
  bool heights = plan.final_swing_height > 0;
  for (const Step& s : plan.steps) heights = heights || s.swing_height > 0;
  for (const Step& s : plan.steps) {
    steps.push_back({s.x, s.y, s.theta_deg});
    if (heights) steps.back().push_back(s.swing_height);
  }
  for (const Footprint& f : plan.footprints)
    footprints.push_back({{"foot", robot::to_string(f.foot)}, {"x", f.x}, {"y", f.y}, {"theta_deg", f.theta_deg}});
  support::Json doc = {{"found", plan.found},
          {"planner", plan.planner},
          {"seed", plan.seed},
          {"time_s", plan.time_s},
          {"collision_checks", plan.collision_checks},
          {"tree_nodes", plan.tree_nodes},
          {"first_support", robot::to_string(plan.first_support)},
          {"steps", steps},
          {"footprints", footprints},
          {"cost", plan.cost ? support::Json(*plan.cost) : support::Json(nullptr)}};
  if (heights) doc["final_swing_height"] = plan.final_swing_height;
  if (plan.steps_first) doc["steps_first"] = *plan.steps_first;
  if (plan.time_first_s) doc["time_first_s"] = *plan.time_first_s;
  if (plan.checks_first) doc["checks_first"] = *plan.checks_first;
  doc["exact_checks"] = plan.exact_checks;
  doc["exact_rejections"] = plan.exact_rejections;
  return doc;
}

Plan plan_from_json(const support::Json& json, const std::string& where) {
  support::JsonField root(json, where);
  root.expect_object();
  root.expect_keys({"found", "planner", "seed", "time_s", "collision_checks", "tree_nodes", "first_support", "steps",
                    "footprints", "cost", "final_swing_height", "steps_first", "time_first_s", "checks_first", "exact_checks",
                    "exact_rejections"});
  Plan plan;
  plan.found = root["found"].as_bool();
  plan.planner = root["planner"].as_string();
  plan.seed = root["seed"].as_uint64();
  plan.time_s = root["time_s"].as_double();
  plan.collision_checks = root["collision_checks"].as_uint64();
  plan.tree_nodes = root["tree_nodes"].as_uint64();
  plan.first_support = parse_side(root["first_support"]);
  const support::JsonField steps = root["steps"];
  for (std::size_t i = 0, n = steps.expect_array(); i < n; ++i) {
    const support::JsonField s = steps[i];
    const std::size_t m = s.expect_array();
    if (m != 3 && m != 4) s.fail("expected [x, y, theta_deg] or [x, y, theta_deg, swing_height]");
    plan.steps.push_back({s[0].as_double(), s[1].as_double(), s[2].as_double(), m == 4 ? s[3].as_double() : 0.0});
    if (m == 4 && !(plan.steps.back().swing_height > 0)) s[3].fail("swing_height must be positive");
  }
  if (root.has("final_swing_height")) {
    plan.final_swing_height = root["final_swing_height"].as_double();
    if (!(plan.final_swing_height > 0)) root["final_swing_height"].fail("must be positive");
  }
  if (root.has("steps_first")) plan.steps_first = root["steps_first"].as_uint64();
  if (root.has("time_first_s")) plan.time_first_s = root["time_first_s"].as_double();
  if (root.has("checks_first")) plan.checks_first = root["checks_first"].as_uint64();
  if (root.has("exact_checks")) plan.exact_checks = root["exact_checks"].as_uint64();
  if (root.has("exact_rejections")) plan.exact_rejections = root["exact_rejections"].as_uint64();
  const support::JsonField fps = root["footprints"];
  const std::size_t n = fps.expect_array(1);
  if (n != plan.steps.size() + 1) fps.fail("expected one footprint more than there are steps");
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField f = fps[i];
    f.expect_object();
    f.expect_keys({"foot", "x", "y", "theta_deg"});
    plan.footprints.push_back({parse_side(f["foot"]), f["x"].as_double(), f["y"].as_double(), f["theta_deg"].as_double()});
  }
  if (plan.footprints[0].foot != plan.first_support) fps[0]["foot"].fail("must be first_support");
  for (std::size_t k = 0; k + 1 < n; ++k) {
    const Footprint expected = successor(plan.footprints[k], plan.steps[k]);
    const Footprint& got = plan.footprints[k + 1];
    const double dtheta = std::remainder(expected.theta_deg - got.theta_deg, 360.0);
    if (got.foot != expected.foot) fps[k + 1]["foot"].fail("feet must alternate");
    if (std::hypot(expected.x - got.x, expected.y - got.y) > 1e-6 || std::abs(dtheta) > 1e-6)
      fps[k + 1].fail("not the successor of the previous footprint by steps[" + std::to_string(k) + "]");
  }
  const support::JsonField cost = root["cost"];
  if (!cost.json().is_null()) plan.cost = cost.as_double();
  if (plan.found && !plan.cost) cost.fail("a found plan has a cost");
  return plan;
}

Plan read_plan(const std::filesystem::path& path) {
  return plan_from_json(support::read_json_file(path), path.string());
}

void write_plan(const std::filesystem::path& path, const Plan& plan) {
  support::write_file_atomic(path, plan_to_json(plan).dump(1) + "\n");
}

}  // namespace footlab::planners::scene
