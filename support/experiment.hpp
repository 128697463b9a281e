#pragma once
// Experiments that `footlab sweep` runs over a parameter grid x seeds. A module exposes
//   std::vector<support::Experiment> <module>::experiments();
// A run is a pure function of its parameters and seed, so a sweep can be sharded, resumed
// and merged without changing any result.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "support/json.hpp"

namespace footlab::support {

struct Experiment {
  std::string name;         // "bounds.covering"
  std::string description;  // one sentence
  Json defaults;            // every parameter with its default; a config naming another is an error
  // Runs once; `params` holds every key of `defaults`. Returns an object of metrics (numbers,
  // or strings for categorical outcomes). Bad parameter values throw InputError naming the key.
  std::function<Json(const JsonField& params, std::uint64_t seed)> run;
};

}  // namespace footlab::support
