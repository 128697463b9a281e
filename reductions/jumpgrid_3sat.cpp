#include "reductions/jumpgrid_3sat.hpp"

#include "support/error.hpp"

namespace footlab::reductions {

namespace {

// Fine lattice offsets from S of the reference point (t, u), given in quarter units (4t, 4u):
// x - S.x = 2 (t + u), S.y - y = 2 (t - u).
LatticePoint from_quarters(const LatticePoint& start, __int128 t4, __int128 u4) {
  const __int128 dx = (t4 + u4) / 2, dy = (t4 - u4) / 2;
  ensure((t4 + u4) % 2 == 0, "from_quarters: point off the lattice");
  const __int128 limit = kCoordinateLimit;
  const __int128 x = start.x + dx, y = start.y - dy;
  ensure(x > -limit && x < limit && y > -limit && y < limit, "from_quarters: coordinate beyond 2^63 - 1");
  return {std::int64_t(x), std::int64_t(y)};
}

// The sieve of one clause: with sigma = u - M L (t - time) (constant along a strip), lane
// jM + beta meets the sieve at time time + j, where its offset o is at sigma = beta L + o. Every
// sigma in [-1, ML - 1] is blocked except the open slots; sigma = -1 is the point just before
// block j at time + j, which closes the one diagonal step that would slip between blocks j - 1
// and j. Each maximal run of blocked sigma is one parallelogram over the times of all blocks.
void add_sieve(JumpInstance& instance, const SieveLayout& layout, const ClauseSieve& sieve,
               const std::array<int, 3>& clause) {
  const std::int64_t L = layout.lane_width, M = sieve.period, ML = M * L;
  auto add_run = [&](std::int64_t first, std::int64_t last) {
    // The blocks j in which a lane jM + beta of the run (beta in [first / L, last / L]) is covered.
    const std::int64_t j_lo = -floor_div(-(sieve.lane_lo - floor_div(last, L)), M);
    const std::int64_t j_hi = floor_div(sieve.lane_hi - floor_div(first, L), M);
    // sigma in [first - 1/2, last + 1/2], t - time in [j_lo, j_hi], in quarter units: with even
    // quarters on both a vertex is a lattice point (ML is even), and the strip ends exactly at the
    // first and last block (their points lie on its closed ends, so they are blocked).
    const __int128 s_lo = 4 * __int128(first) - 2, s_hi = 4 * __int128(last) + 2;
    // A strip of one block ends half a step before and after it instead (no lattice time there).
    const __int128 q_lo = 4 * __int128(j_lo) - (j_lo == j_hi ? 2 : 0), q_hi = 4 * __int128(j_hi) + (j_lo == j_hi ? 2 : 0);
    auto vertex = [&](__int128 s4, __int128 q4) {
      return from_quarters(instance.start, 4 * __int128(sieve.time) + q4, s4 + __int128(ML) * q4);
    };
    instance.polygons.push_back({vertex(s_lo, q_lo), vertex(s_hi, q_lo), vertex(s_hi, q_hi), vertex(s_lo, q_hi)});
  };
  std::int64_t run_start = -1;
  for (std::int64_t beta = 0; beta < M; ++beta)
    for (std::int64_t slot = 0; slot < kSlotCount; ++slot)
      if (slot_open(layout, clause, slot, beta)) {
        const std::int64_t hole = beta * L + kSlotPitch * slot;  // the slot holds hole, hole + 1
        add_run(run_start, hole - 1);
        run_start = hole + 2;
      }
  add_run(run_start, ML - 1);
}

}  // namespace

JumpInstance reduce_3sat_to_jumpgrid(const Cnf3& formula) {
  const SieveLayout layout = plan_sieve_layout(formula);
  JumpInstance instance;
  instance.start = {0, 0};
  // G - S = (2T, -2T) = (4a, -4b) with a = b = T/2: ref = T (the reference lemma).
  instance.goal = {2 * layout.horizon, -2 * layout.horizon};
  instance.ref = layout.horizon;
  for (const ClauseSieve& sieve : layout.sieves) add_sieve(instance, layout, sieve, formula.clauses[sieve.clause]);
  support::Json sieves = support::Json::array();
  for (const auto& s : layout.sieves) sieves.push_back({{"clause", s.clause + 1}, {"period", s.period}, {"time", s.time}});
  instance.construction = {{"reduction", "3sat-jumpgrid"},
                           {"layout", "crt-sieves"},
                           {"variables", formula.variables},
                           {"clauses", formula.clauses.size()},
                           {"moduli", layout.moduli},
                           {"lane_width", layout.lane_width},
                           {"lanes", {layout.lane_lo, layout.lane_hi}},
                           {"sieves", sieves},
                           {"dimacs", to_dimacs(formula)}};
  ensure(instance.polygons.size() == expected_polygon_count(formula), "reduce_3sat_to_jumpgrid: polygon count");
  return instance;
}

std::uint64_t expected_polygon_count(const Cnf3& formula) {
  const std::vector<std::int64_t> moduli = sieve_moduli(formula.variables);
  std::uint64_t count = 0;
  for (const auto& clause : formula.clauses) {
    std::uint64_t m[3];
    for (int s = 0; s < 3; ++s) m[s] = std::uint64_t(moduli[std::size_t(std::abs(clause[s]) - 1)]);
    count += 1 + m[1] * m[2] + m[0] * m[2] + m[0] * m[1];
  }
  return count;
}

std::uint64_t expected_vertex_count(const Cnf3& formula) { return 4 * expected_polygon_count(formula); }

std::optional<TimePosition> time_position(const JumpInstance& instance, const LatticePoint& p) {
  const std::int64_t dx = p.x - instance.start.x, dz = instance.start.y - p.y;
  if (dx % 4 != 0 || dz % 4 != 0) return std::nullopt;
  return TimePosition{dx / 4 + dz / 4, dx / 4 - dz / 4};
}

LatticePoint lattice_point(const JumpInstance& instance, const TimePosition& tu) {
  return from_quarters(instance.start, 4 * __int128(tu.t), 4 * __int128(tu.u));
}

std::optional<DecodedPath> decode_path(const JumpInstance& instance, const Cnf3& formula,
                                       const std::vector<LatticePoint>& path) {
  if (!instance.ref || path.empty() || std::int64_t(path.size()) - 1 != *instance.ref) return std::nullopt;
  const SieveLayout layout = plan_sieve_layout(formula);
  std::vector<TimePosition> walk;
  for (const auto& p : path) {
    const auto tu = time_position(instance, p);
    if (!tu) return std::nullopt;
    walk.push_back(*tu);
  }
  DecodedPath decoded;
  decoded.slots.assign(formula.clauses.size(), -1);
  std::optional<std::int64_t> lane;
  for (const ClauseSieve& sieve : layout.sieves) {
    // The walk meets the sieve where t = sieve_time(lane of u) (docs: "Why it works").
    const std::int64_t ML = sieve.period * layout.lane_width;
    std::size_t i = 0;
    while (i < walk.size() && walk[i].t < sieve.time + floor_div(walk[i].u, ML)) ++i;
    if (i == walk.size() || walk[i].t != sieve.time + floor_div(walk[i].u, ML)) return std::nullopt;
    const std::int64_t n = lane_of(layout, walk[i].u), offset = walk[i].u - n * layout.lane_width;
    const std::int64_t slot = offset / kSlotPitch;
    if (offset >= kSlotWindow || offset % kSlotPitch > 1) return std::nullopt;
    if (!slot_open(layout, formula.clauses[sieve.clause], slot, n)) return std::nullopt;
    if (lane && *lane != n) return std::nullopt;
    lane = n;
    decoded.slots[sieve.clause] = slot;
    decoded.crossings.push_back(path[i]);
  }
  decoded.lane = *lane;
  decoded.assignment = assignment_of_lane(layout, *lane);
  decoded.satisfies = satisfies(formula, decoded.assignment);
  return decoded;
}

}  // namespace footlab::reductions
