#include "planners/discrete/solve_result_json.hpp"

#include "planners/scene/plan.hpp"

namespace footlab::planners::discrete {

namespace {
support::Json triple(double a, double b, double c) { return support::Json::array({a, b, c}); }
}  // namespace

void to_json(support::Json& json, const SolveResult& r) {
  support::Json anytime = support::Json::array();
  for (const AnytimeRecord& a : r.anytime) anytime.push_back(triple(a.time_s, a.cost, a.inflation));
  json = {{"plan", scene::plan_to_json(r.plan)},
          {"status", static_cast<int>(r.status)},
          {"counts",
           {r.counts.checks, r.counts.sole_rejections, r.counts.upper_body_rejections, r.counts.lower_leg_rejections}},
          {"iterations", r.iterations},
          {"anytime", anytime}};
}

void from_json(const support::Json& json, SolveResult& r) {
  r.plan = scene::plan_from_json(json.at("plan"), "a shared solve result");
  r.status = static_cast<Status>(json.at("status").get<int>());
  const support::Json& c = json.at("counts");
  r.counts = {c[0].get<std::uint64_t>(), c[1].get<std::uint64_t>(), c[2].get<std::uint64_t>(), c[3].get<std::uint64_t>()};
  r.iterations = json.at("iterations").get<std::uint64_t>();
  r.anytime.clear();
  for (const auto& a : json.at("anytime")) r.anytime.push_back({a[0].get<double>(), a[1].get<double>(), a[2].get<double>()});
}

}  // namespace footlab::planners::discrete
