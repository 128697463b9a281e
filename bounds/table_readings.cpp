#include "bounds/table_readings.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "support/parallel.hpp"
#include "support/progress.hpp"

namespace footlab::bounds {

const std::vector<ThesisRow>& table_4_1() {
  static const std::vector<ThesisRow> rows{{1000, 54.1},     {10000, 29.3},    {100000, 16.5},
                                           {1000000, 9.4},   {10000000, 5.4},  {100000000, 3.0}};
  return rows;
}

std::string Reading::label() const {
  char buf[128];
  std::snprintf(buf, sizeof buf, "lambda_max = %.4g pi, %s, %s", lambda_max / kPi, to_string(convention).c_str(),
                to_string(variant).c_str());
  return buf;
}

std::vector<Reading> table_readings(const Parameters& base, const std::vector<double>& lambda_max_values,
                                    const std::vector<Variant>& variants, int jobs, bool progress) {
  std::vector<Reading> readings;
  for (double lm : lambda_max_values)
    for (Convention c : {Convention::half, Convention::full})
      for (Variant v : variants) {
        Reading r;
        r.lambda_max = lm;
        r.convention = c;
        r.variant = v;
        readings.push_back(r);
      }
  support::Progress bar("table-4.1 readings", readings.size(), progress);
  support::parallel_for(readings.size(), jobs, [&](std::size_t i) {
    Reading& r = readings[i];
    Parameters p = base;
    p.lambda_max = r.lambda_max;
    p.validate("lambda_max reading");
    const CoveringProblem problem(p, r.variant, r.convention);
    for (const ThesisRow& row : table_4_1()) {
      r.rows.push_back(best_covering(problem, row.points));
      const CoveringResult& c = r.rows.back();
      const double deviation = c.found ? std::fabs(100 * c.margin - row.margin_cm) / row.margin_cm
                                       : std::numeric_limits<double>::infinity();
      r.max_relative_deviation = std::max(r.max_relative_deviation, deviation);
    }
    bar.advance();
  });
  bar.finish();
  return readings;
}

}  // namespace footlab::bounds
