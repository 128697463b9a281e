#include "reductions/jumpgrid_3sat.hpp"

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

LatticePolygon rectangle(std::int64_t xlo, std::int64_t ylo, std::int64_t xhi, std::int64_t yhi) {
  return {{xlo, ylo}, {xhi, ylo}, {xhi, yhi}, {xlo, yhi}};
}

bool group_falsifies(std::uint64_t group, const std::array<int, 3>& clause) {
  for (int lit : clause) {
    const bool value = (group >> (std::abs(lit) - 1)) & 1;
    if (value == (lit > 0)) return false;
  }
  return true;
}

// Row of clause c (0-based), on the reference lattice: the first clause on top.
std::int64_t clause_row(std::size_t clauses, std::size_t c) { return 4 * std::int64_t(clauses - c); }

void check_size(const Cnf3& formula) {
  if (formula.variables > kMaxLaneVariables)
    throw InputError("formula", "the lane layout has 2^k lanes; k = " + std::to_string(formula.variables) +
                                    " exceeds its limit of " + std::to_string(kMaxLaneVariables));
  if (formula.clauses.empty()) throw InputError("formula", "the formula has no clauses");
}

}  // namespace

JumpInstance reduce_3sat_to_jumpgrid(const Cnf3& formula) {
  check_size(formula);
  const std::uint64_t lanes = std::uint64_t{1} << formula.variables;
  const std::size_t K = formula.clauses.size();
  const std::int64_t top = clause_row(K, 0), bottom = clause_row(K, K - 1);
  JumpInstance instance;
  instance.start = {0, top + 4};
  instance.goal = {kLanePitch * std::int64_t(lanes - 1), bottom - 4};
  // Walls: the reference point midway between two lanes is blocked on every clause row, so a
  // monotone reference walk cannot change lanes there. Blockers: the reference point of lane g
  // on the row of a clause g falsifies. Walls and blockers are 1 apart: disjoint.
  for (std::uint64_t g = 0; g + 1 < lanes; ++g) {
    const std::int64_t mid = kLanePitch * std::int64_t(g) + kLanePitch / 2;
    instance.polygons.push_back(rectangle(mid - 1, bottom - 1, mid + 1, top + 1));
  }
  for (std::size_t c = 0; c < K; ++c)
    for (std::uint64_t g = 0; g < lanes; ++g)
      if (group_falsifies(g, formula.clauses[c])) {
        const std::int64_t x = kLanePitch * std::int64_t(g), y = clause_row(K, c);
        instance.polygons.push_back(rectangle(x - 1, y - 1, x + 1, y + 1));
      }
  // The reference lemma: G - S = (4a, -4b) gives ref = a + b.
  instance.ref = (instance.goal.x - instance.start.x) / 4 + (instance.start.y - instance.goal.y) / 4;
  instance.construction = {{"reduction", "3sat-jumpgrid"},
                           {"layout", "lanes"},
                           {"variables", formula.variables},
                           {"clauses", K},
                           {"lane_pitch", kLanePitch},
                           {"lane_top", top},
                           {"lane_bottom", bottom},
                           {"dimacs", to_dimacs(formula)}};
  ensure(instance.polygons.size() == expected_polygon_count(formula), "reduce_3sat_to_jumpgrid: polygon count");
  return instance;
}

std::uint64_t expected_polygon_count(const Cnf3& formula) {
  const std::uint64_t lanes = std::uint64_t{1} << formula.variables;
  return lanes - 1 + formula.clauses.size() * (lanes / 8);
}

std::uint64_t expected_vertex_count(const Cnf3& formula) { return 4 * expected_polygon_count(formula); }

std::optional<DecodedPath> decode_path(const JumpInstance& instance, const Cnf3& formula,
                                       const std::vector<LatticePoint>& path) {
  if (!instance.ref || path.empty() || std::int64_t(path.size()) - 1 != *instance.ref) return std::nullopt;
  const std::int64_t top = clause_row(formula.clauses.size(), 0);
  const std::int64_t bottom = clause_row(formula.clauses.size(), formula.clauses.size() - 1);
  std::optional<std::int64_t> lane_x;
  for (const auto& p : path) {
    if (p.y < bottom || p.y > top) continue;
    if (lane_x && *lane_x != p.x) return std::nullopt;
    lane_x = p.x;
  }
  if (!lane_x || *lane_x < 0 || *lane_x % kLanePitch != 0) return std::nullopt;
  const std::uint64_t group = std::uint64_t(*lane_x / kLanePitch);
  if (group >= (std::uint64_t{1} << formula.variables)) return std::nullopt;
  DecodedPath decoded{group, assignment_of_group(formula.variables, group), false};
  decoded.satisfies = satisfies(formula, decoded.assignment);
  return decoded;
}

}  // namespace footlab::reductions
