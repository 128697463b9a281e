#include "experiments/catalog.hpp"

#include "bounds/claims.hpp"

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
  return claims;
}

std::vector<support::Experiment> all_experiments() {
  std::vector<support::Experiment> experiments;
  append(experiments, bounds::experiments());
  return experiments;
}

}  // namespace footlab::experiments
