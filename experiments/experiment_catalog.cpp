// all_experiments() of catalog.hpp, apart from the claims: `sweep` needs only these modules, and
// so does what links footlab_experiments_core (the fuzz target of sweep configs).
#include "bounds/claims.hpp"
#include "experiments/catalog.hpp"
#include "reductions/subset_sum_claims.hpp"

namespace footlab::experiments {

std::vector<support::Experiment> all_experiments() {
  std::vector<support::Experiment> experiments = bounds::experiments();
  for (auto& e : reductions::subset_sum_experiments()) experiments.push_back(std::move(e));
  return experiments;
}

}  // namespace footlab::experiments
