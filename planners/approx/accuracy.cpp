#include "planners/approx/accuracy.hpp"

#include "support/rng.hpp"

namespace footlab::planners::approx {

namespace {
double ratio(std::uint64_t a, std::uint64_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }
}  // namespace

double SignAccuracy::accuracy() const { return ratio(true_positive + true_negative, points); }
double SignAccuracy::misclassified() const { return ratio(false_positive + false_negative, points); }
double SignAccuracy::false_positive_rate() const { return ratio(false_positive, false_positive + true_negative); }
double SignAccuracy::false_negative_rate() const { return ratio(false_negative, false_negative + true_positive); }
double SignAccuracy::positive_predictive_value() const { return ratio(true_positive, true_positive + false_positive); }
double SignAccuracy::negative_predictive_value() const { return ratio(true_negative, true_negative + false_negative); }

void SignAccuracy::add(double truth, double approximation) {
  ++points;
  const bool t = truth > 0, a = approximation > 0;
  if (t && a) ++true_positive;
  else if (!t && !a) ++true_negative;
  else if (a) ++false_positive;
  else ++false_negative;
}

support::Json SignAccuracy::to_json() const {
  return {{"points", points},
          {"accuracy", accuracy()},
          {"false_positive_rate", false_positive_rate()},
          {"false_negative_rate", false_negative_rate()},
          {"positive_predictive_value", positive_predictive_value()},
          {"negative_predictive_value", negative_predictive_value()},
          {"true_positive", true_positive},
          {"true_negative", true_negative},
          {"false_positive", false_positive},
          {"false_negative", false_negative}};
}

std::vector<double> uniform_points(const Box& box, std::size_t count, std::uint64_t seed) {
  support::Rng rng(seed);
  const std::size_t m = box.dimension();
  std::vector<double> out(count * m);
  for (std::size_t p = 0; p < count; ++p)
    for (std::size_t i = 0; i < m; ++i) out[p * m + i] = rng.uniform(box.lo[i], box.hi[i]);
  return out;
}

}  // namespace footlab::planners::approx
