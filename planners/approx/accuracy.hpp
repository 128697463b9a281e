#pragma once
// The accuracy measures of §3.5.1 on test points: share of correct signs, false-positive and
// false-negative rates, and the thesis's "correct when positive / negative" shares.
#include <cstdint>
#include <vector>

#include "planners/approx/box.hpp"
#include "support/json.hpp"

namespace footlab::planners::approx {

struct SignAccuracy {
  std::uint64_t points = 0;
  std::uint64_t true_positive = 0, true_negative = 0, false_positive = 0, false_negative = 0;

  double accuracy() const;                 // correct signs / points
  double misclassified() const;            // wrong signs / points: estimates volume(Err_n) / volume(B0)
  double false_positive_rate() const;      // approximation > 0 among points with C <= 0
  double false_negative_rate() const;      // approximation <= 0 among points with C > 0
  double positive_predictive_value() const;  // C > 0 among points with approximation > 0 (98.8% in §3.5.1)
  double negative_predictive_value() const;  // C <= 0 among points with approximation <= 0 (99.9%)
  void add(double truth, double approximation);  // "positive" means > 0, as in Algorithm 1
  support::Json to_json() const;
};

// `count` points uniform in `box` (m per point), from `seed`.
std::vector<double> uniform_points(const Box& box, std::size_t count, std::uint64_t seed);

}  // namespace footlab::planners::approx
