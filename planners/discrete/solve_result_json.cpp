#include "planners/discrete/solve_result_json.hpp"

namespace footlab::planners::discrete {

namespace {

support::Json triple(double a, double b, double c) { return support::Json::array({a, b, c}); }

support::Json plan_json(const scene::Plan& p) {
  support::Json steps = support::Json::array(), footprints = support::Json::array();
  for (const scene::Step& s : p.steps) steps.push_back(triple(s.x, s.y, s.theta_deg));
  for (const scene::Footprint& f : p.footprints)
    footprints.push_back({static_cast<int>(f.foot), f.x, f.y, f.theta_deg});
  return {{"found", p.found},
          {"planner", p.planner},
          {"seed", p.seed},
          {"time_s", p.time_s},
          {"collision_checks", p.collision_checks},
          {"tree_nodes", p.tree_nodes},
          {"first_support", static_cast<int>(p.first_support)},
          {"steps", steps},
          {"footprints", footprints},
          {"cost", p.cost ? support::Json(*p.cost) : support::Json()}};
}

scene::Plan plan_of(const support::Json& j) {
  scene::Plan p;
  p.found = j.at("found").get<bool>();
  p.planner = j.at("planner").get<std::string>();
  p.seed = j.at("seed").get<std::uint64_t>();
  p.time_s = j.at("time_s").get<double>();
  p.collision_checks = j.at("collision_checks").get<std::uint64_t>();
  p.tree_nodes = j.at("tree_nodes").get<std::uint64_t>();
  p.first_support = static_cast<robot::Side>(j.at("first_support").get<int>());
  for (const auto& s : j.at("steps")) p.steps.push_back({s[0].get<double>(), s[1].get<double>(), s[2].get<double>()});
  for (const auto& f : j.at("footprints"))
    p.footprints.push_back(
        {static_cast<robot::Side>(f[0].get<int>()), f[1].get<double>(), f[2].get<double>(), f[3].get<double>()});
  if (!j.at("cost").is_null()) p.cost = j.at("cost").get<double>();
  return p;
}

}  // namespace

void to_json(support::Json& json, const SolveResult& r) {
  support::Json anytime = support::Json::array();
  for (const AnytimeRecord& a : r.anytime) anytime.push_back(triple(a.time_s, a.cost, a.inflation));
  json = {{"plan", plan_json(r.plan)},
          {"status", static_cast<int>(r.status)},
          {"counts",
           {r.counts.checks, r.counts.sole_rejections, r.counts.upper_body_rejections, r.counts.lower_leg_rejections}},
          {"iterations", r.iterations},
          {"anytime", anytime}};
}

void from_json(const support::Json& json, SolveResult& r) {
  r.plan = plan_of(json.at("plan"));
  r.status = static_cast<Status>(json.at("status").get<int>());
  const support::Json& c = json.at("counts");
  r.counts = {c[0].get<std::uint64_t>(), c[1].get<std::uint64_t>(), c[2].get<std::uint64_t>(), c[3].get<std::uint64_t>()};
  r.iterations = json.at("iterations").get<std::uint64_t>();
  r.anytime.clear();
  for (const auto& a : json.at("anytime")) r.anytime.push_back({a[0].get<double>(), a[1].get<double>(), a[2].get<double>()});
}

}  // namespace footlab::planners::discrete
