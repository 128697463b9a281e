// 3-SAT -> jump grid end to end: generate -> validate -> solve -> decode (App. D), and the
// sieve geometry checked point by point with the exact blocked-point test.
#include <gtest/gtest.h>

#include "reductions/jumpgrid_3sat.hpp"
#include "reductions/jumpgrid_solve.hpp"
#include "reductions/sat3_family.hpp"
#include "support/error.hpp"
#include "support/rng.hpp"

namespace footlab::reductions {
namespace {

void check_end_to_end(const Cnf3& f) {
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  // Round trip through JSON re-validates every polygon and disjointness exactly.
  const JumpInstance back = parse_jump_instance(jump_instance_to_json(i), "generated");
  ASSERT_EQ(back.polygons.size(), expected_polygon_count(f));
  ASSERT_EQ(vertex_count(back), expected_vertex_count(f));
  const JumpSolution s = solve_instance(back);
  ASSERT_TRUE(s.jumps);
  ASSERT_EQ(path_error(back, s.path), std::nullopt);
  ASSERT_GE(*s.jumps, *back.ref);
  const bool sat = solve_with_cadical(f).has_value();
  ASSERT_EQ(sat, *s.jumps == *back.ref) << to_dimacs(f);
  const auto decoded = decode_path(back, f, s.path);
  if (sat) {
    ASSERT_TRUE(decoded);
    EXPECT_TRUE(decoded->satisfies) << to_dimacs(f);
  } else {
    EXPECT_FALSE(decoded);
  }
  if (s.stats.cells <= 4'000'000) {
    EXPECT_EQ(solve_instance(back, JumpSolver::queue).jumps, s.jumps);
  }
}

TEST(Jumpgrid3Sat, TinyFormulasEndToEnd) {
  check_end_to_end(parse_dimacs_3cnf("p cnf 3 1\n1 2 3 0\n", "f"));
  check_end_to_end(parse_dimacs_3cnf("p cnf 3 2\n1 2 3 0\n-1 -2 -3 0\n", "f"));
  check_end_to_end(all_sign_patterns());
  for (const auto& f : three_variable_formulas_up_to_symmetry(3)) check_end_to_end(f);
}

TEST(Jumpgrid3Sat, SevenPatternsHaveExactlyOneSolution) {
  Cnf3 f = all_sign_patterns();
  // Without sign pattern 5, only v1 = v3 = 1, v2 = 0 satisfies every clause.
  f.clauses.erase(f.clauses.begin() + 5);
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  const JumpSolution s = solve_instance(i);
  ASSERT_EQ(s.jumps, i.ref);
  const auto decoded = decode_path(i, f, s.path);
  ASSERT_TRUE(decoded);
  EXPECT_EQ(decoded->assignment, assignment_of_group(3, 5));
  EXPECT_TRUE(decoded->satisfies);
}

TEST(Jumpgrid3Sat, RandomFormulasEndToEnd) {
  support::Rng rng(5);
  for (int t = 0; t < 40; ++t) check_end_to_end(random_3cnf(3, int(rng.between(1, 24)), rng.next()));
  for (int t = 0; t < 4; ++t) check_end_to_end(random_3cnf(4, int(rng.between(1, 12)), rng.next()));
}

TEST(Jumpgrid3Sat, PolygonCountFormula) {
  for (int k = 3; k <= kMaxSieveVariables; ++k)
    for (int K : {1, 4}) {
      const Cnf3 f = random_3cnf(k, K, std::uint64_t(k * 100 + K));
      const JumpInstance i = reduce_3sat_to_jumpgrid(f);
      std::uint64_t expected = 0;  // 1 + bc + ac + ab per clause, the moduli being the primes of its variables
      const std::int64_t primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23};
      for (const auto& c : f.clauses) {
        const std::uint64_t a = primes[std::abs(c[0]) - 1], b = primes[std::abs(c[1]) - 1], d = primes[std::abs(c[2]) - 1];
        expected += 1 + b * d + a * d + a * b;
      }
      EXPECT_EQ(i.polygons.size(), expected) << "k = " << k;
      EXPECT_EQ(vertex_count(i), 4 * i.polygons.size());
      if (k <= 6) {
        EXPECT_NO_THROW(validate_instance(i, "generated"));
      }
    }
}

// Every reference point of a lane at the time it meets a sieve is blocked except the open slots
// of that lane; one step before and after, the lane's slot window is free. Checked with the exact
// point-in-polygon test on every lane the sieves cover, independently of how the strips are made.
// A generated instance and the exact blocked-point test at reference coordinates (t, u):
// the point S + (2 (t + u), -2 (t - u)).
struct SieveWorld {
  explicit SieveWorld(const std::string& dimacs)
      : f(parse_dimacs_3cnf(dimacs, "f")), i(reduce_3sat_to_jumpgrid(f)), layout(plan_sieve_layout(f)), obstacles(i) {}
  bool blocked(std::int64_t t, std::int64_t u) const {
    return obstacles.blocked({i.start.x + 2 * (t + u), i.start.y - 2 * (t - u)});
  }
  const Cnf3 f;
  const JumpInstance i;
  const SieveLayout layout;
  const ObstacleIndex obstacles;
};

TEST(Jumpgrid3Sat, SievesBlockExactlyTheClosedSlots) {
  const SieveWorld w("p cnf 4 3\n1 -2 3 0\n-1 2 4 0\n2 -3 -4 0\n");
  const SieveLayout& layout = w.layout;
  const std::int64_t L = layout.lane_width;
  for (const ClauseSieve& sieve : layout.sieves)
    for (std::int64_t n = sieve.lane_lo; n <= sieve.lane_hi; ++n) {
      const std::int64_t t = sieve_time(sieve, n);
      for (std::int64_t o = 0; o < L; ++o) {
        const std::int64_t u = n * L + o;
        if ((t - u) % 2 != 0) continue;  // not a reference point at that time
        const bool open = o < kSlotWindow && o % kSlotPitch <= 1 &&
                          slot_open(layout, w.f.clauses[sieve.clause], o / kSlotPitch, n);
        ASSERT_EQ(w.blocked(t, u), !open) << "lane " << n << " offset " << o;
        if (o < kSlotWindow) {
          for (std::int64_t dt : {-1, 1}) ASSERT_FALSE(w.blocked(t + dt, u + 1));
        }
      }
    }
}

// No step of a reference walk jumps over a sieve: from a point one step before the sieve
// (g = t - sieve_time(lane of u) = -1) to one after it (g = +1) the landing point is blocked.
TEST(Jumpgrid3Sat, NoStepSlipsThroughASieve) {
  const SieveWorld w("p cnf 4 4\n1 -2 3 0\n-1 2 4 0\n2 -3 -4 0\n1 2 3 0\n");
  const SieveLayout& layout = w.layout;
  std::size_t guarded = 0;
  for (const ClauseSieve& sieve : layout.sieves) {
    auto g = [&](std::int64_t t, std::int64_t u) { return t - sieve_time(sieve, lane_of(layout, u)); };
    for (std::int64_t u = sieve.lane_lo * layout.lane_width; u < (sieve.lane_hi + 1) * layout.lane_width; ++u) {
      const std::int64_t t = sieve_time(sieve, lane_of(layout, u)) - 1;
      if ((t - u) % 2 != 0 || w.blocked(t, u)) continue;
      for (std::int64_t du : {-1, 1})
        if (g(t + 1, u + du) > 0) {
          ++guarded;
          ASSERT_TRUE(w.blocked(t + 1, u + du)) << "u = " << u << ", t = " << t;
        }
    }
  }
  EXPECT_GT(guarded, 0u);  // the layout has block boundaries where such a step exists
}

// The timing conditions the correctness argument needs, checked lane by lane.
TEST(Jumpgrid3Sat, LayoutConfinesWalkersToTheirLane) {
  support::Rng rng(11);
  for (int trial = 0; trial < 30; ++trial) {
    const Cnf3 f = random_3cnf(int(rng.between(3, 5)), int(rng.between(1, 12)), rng.next());
    const SieveLayout layout = plan_sieve_layout(f);
    const std::int64_t L = layout.lane_width;
    for (std::size_t c = 0; c + 1 < layout.sieves.size(); ++c)
      for (std::int64_t n = layout.lane_lo; n <= layout.lane_hi; ++n) {
        const std::int64_t gap = sieve_time(layout.sieves[c + 1], n) - sieve_time(layout.sieves[c], n);
        ASSERT_GE(gap, kLevellingTime);        // any slot of the lane reachable from any slot
        ASSERT_LT(gap + 1, L - (kSlotWindow - 1));  // no slot of a neighbouring lane reachable
      }
    // Every assignment has a lane whose slots S reaches before the first sieve and G after the last.
    for (std::int64_t n = -(layout.lanes / 2); n < layout.lanes - layout.lanes / 2; ++n)
      for (std::int64_t o : {std::int64_t{0}, kSlotWindow - 1}) {
        ASSERT_LE(std::abs(n * L + o), sieve_time(layout.sieves.front(), n));
        ASSERT_LE(std::abs(n * L + o), layout.horizon - sieve_time(layout.sieves.back(), n));
      }
    // Each sieve covers every position a walker can reach (|u| <= min(t, T - t)) when it meets
    // the sieve, up to its neighbouring lanes.
    for (const ClauseSieve& sieve : layout.sieves)
      for (std::int64_t n = layout.lane_lo; n <= layout.lane_hi; ++n) {
        const std::int64_t t = sieve_time(sieve, n);
        const bool reachable = std::min(std::abs(n * L), std::abs(n * L + L - 1)) <= std::min(t, layout.horizon - t) + 1;
        if (reachable) {
          ASSERT_TRUE(sieve.lane_lo <= n && n <= sieve.lane_hi) << "lane " << n << ", sieve lanes " << sieve.lane_lo << ".." << sieve.lane_hi;
        }
      }
    ASSERT_LE(layout.lane_lo * L, -layout.horizon / 2 - 1);
    ASSERT_GE((layout.lane_hi + 1) * L, layout.horizon / 2 + 1);
  }
}

TEST(Jumpgrid3Sat, ChineseRemainderLanes) {
  const SieveLayout layout = plan_sieve_layout(random_3cnf(5, 2, 3));
  for (std::uint64_t g = 0; g < 32; ++g) {
    const Assignment a = assignment_of_group(5, g);
    const std::int64_t lane = lane_of_assignment(layout, a);
    EXPECT_GE(lane, -(layout.lanes / 2));
    EXPECT_LT(lane, layout.lanes - layout.lanes / 2);
    EXPECT_EQ(assignment_of_lane(layout, lane), a);
  }
}

TEST(Jumpgrid3Sat, DecodingRejectsLongerPaths) {
  const Cnf3 f = all_sign_patterns();
  const JumpInstance i = reduce_3sat_to_jumpgrid(f);
  const JumpSolution s = solve_instance(i);
  ASSERT_TRUE(s.jumps);
  EXPECT_GT(*s.jumps, *i.ref);
  EXPECT_FALSE(decode_path(i, f, s.path));
}

TEST(Jumpgrid3Sat, TooManyVariablesRefused) {
  Cnf3 f = random_3cnf(kMaxSieveVariables + 1, 3, 1);
  EXPECT_THROW(reduce_3sat_to_jumpgrid(f), InputError);
}

}  // namespace
}  // namespace footlab::reductions
