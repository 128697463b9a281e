#include "experiments/catalog.hpp"

#include "automata/claims.hpp"
#include "automata/claims_ii.hpp"
#include "experiments/hrp2_sources.hpp"
#include "reductions/subset_sum_claims.hpp"
#include "bounds/claims.hpp"
#include "geometry/claims.hpp"
#include "planners/wpg/claims.hpp"
#include "reductions/jumpgrid_claims.hpp"
#include "planners/approx/claims.hpp"
#include "planners/feasibility/claims.hpp"
#include "planners/compare/claims.hpp"
#include "planners/preview/claims.hpp"
#include "planners/continuous/claims.hpp"
#include "planners/discrete/planning_claims.hpp"
#include "planners/discrete/swept_claims.hpp"
#include "planners/replanning/claims.hpp"
#include "planners/simulation/claims.hpp"

namespace footlab::experiments {

namespace {
template <class T>
void append(std::vector<T>& to, std::vector<T> from) {
  for (auto& x : from) to.push_back(std::move(x));
}
}  // namespace

std::vector<support::Claim> all_claims() {
  std::vector<support::Claim> claims;
  append(claims, bounds::claims());
  append(claims, geometry::claims());
  append(claims, automata::claims());
  append(claims, automata::claims_ii());
  claims.push_back(automata::hrp2_as_2cm_claim(hrp2_sources()));
  append(claims, reductions::subset_sum_claims());
  append(claims, planners::wpg::claims());
  append(claims, planners::preview::claims());
  append(claims, reductions::jumpgrid_claims());
  append(claims, planners::approx::claims());
  append(claims, planners::feasibility::claims());
  append(claims, planners::continuous::claims());
  append(claims, planners::discrete::planning_claims());
  append(claims, planners::compare::claims());
  append(claims, planners::discrete::swept_claims());
  append(claims, planners::replanning::claims());
  append(claims, planners::simulation::claims());
  return claims;
}

}  // namespace footlab::experiments
