#pragma once
// Table 4.1 under the readings of the printed parameters: the thesis prints
// lambda_max = pi/3 = lambda_min, surely a typo; we recompute the table for a grid of
// lambda_max values, both covering conventions and every variant of Theorem 4.3.1, and
// measure how far each reading is from the printed margins. Nothing else is varied.
#include <cstdint>
#include <string>
#include <vector>

#include "bounds/covering.hpp"

namespace footlab::bounds {

struct ThesisRow {
  std::int64_t points;
  double margin_cm;
};
const std::vector<ThesisRow>& table_4_1();  // the six rows printed in Table 4.1

struct Reading {
  double lambda_max = 0;
  Convention convention = Convention::half;
  Variant variant = Variant::proof;
  std::vector<CoveringResult> rows;  // one per row of table_4_1()
  double max_relative_deviation = 0;  // max over rows of |ours - thesis| / thesis (inf if a row has no valid shape)
  std::string label() const;         // "lambda_max = 0.95 pi, full, proof"
};

// Every combination of `lambda_max_values` x {half, full} x `variants`, `base` giving the other
// parameters; `jobs` threads (the result does not depend on it).
std::vector<Reading> table_readings(const Parameters& base, const std::vector<double>& lambda_max_values,
                                    const std::vector<Variant>& variants, int jobs, bool progress);

}  // namespace footlab::bounds
