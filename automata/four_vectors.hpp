#pragma once
// The Four-Vectors property (Prop. 2.3.1) and the decision procedure for reachability with
// finite guards (Thm 2.3.2, Appendix B).
//
// four_vectors_app_c builds the property as Appendix C does (Thm 2.3.3): for a strongly
// connected machine with the U-turn property and two non-collinear transitions t1 = (q, x, y, q'),
// t2 = (p, z, t, p'), every state h gets closed walks of displacements +-(2x, 2y), +-(2z, 2t):
//   A: h -> q, B: q' -> q, R: q -> h (breadth-first trees), U(s): the U-turn path of s,
//   E = B t1 U(q') B^T U(q^T)   : q' -> q, displacement (x, y)
//   F = R U(h) A^T R^T U(h^T)   : q -> h,  displacement -(a, b) where (a, b) = d(A)
//   P = A t1 E F                : h -> h,  displacement (2x, 2y)      (Fig. C.1)
//   P^- = U(h) P^T U(h^T)       : h -> h,  displacement -(2x, 2y)
// With u = (2x, 2y), v = (2z, 2t) and Delta = u2 v1 - u1 v2, the loops of App. B are
//   (Delta, 0) = -v2 u + u2 v,  (0, Delta) = v1 u - u1 v   (and their negatives),
// whose copies of u and v we interleave so that the walk stays near its chord (small d_Delta).
//
// reach_fourvec follows App. B: d_obs, d_Delta, R = d_obs + d_Delta + 1, then the four cases
// (source / target inside S(R) or not) with exhaustive searches inside the box S(R) and
// Lemma B.0.1 outside it. Reachability in the free environment is decided exactly on the
// residue graph Q x (Z / |Delta| Z)^2: with the Four-Vectors loops at every state, q ->*_d g
// holds iff some walk q -> g has displacement = d mod |Delta| (docs/automata-ii.md).
// Every "reachable" answer carries a compressed witness replayed against the guards.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "automata/guarded.hpp"
#include "automata/uturn.hpp"

namespace footlab::automata {

struct FourVectors {
  TransitionId first = 0, second = 0;  // the non-collinear transitions t1, t2
  BigInt ux, uy, vx, vy;               // u = 2 d(t1), v = 2 d(t2)
  std::vector<std::array<Path, 4>> loops;        // per state: +u, -u, +v, -v
  BigInt delta;                                   // u2 v1 - u1 v2 (non-zero)
  std::vector<std::array<Path, 4>> delta_loops;  // per state: (D,0), (-D,0), (0,D), (0,-D)
  std::int64_t d_delta = 0;                       // every delta loop from (q,0,0) stays in S(d_delta)
};

struct FourVectorsAttempt {
  std::optional<FourVectors> property;
  std::string reason;  // why App. C does not apply, when property is empty
};
FourVectorsAttempt four_vectors_app_c(const Machine& machine, UturnPaths& uturn);

struct FourVecResult {
  bool property = false;  // the Four-Vectors property was established
  std::string reason;
  bool reachable = false;
  std::optional<Witness> witness;  // present iff reachable; replayed against the guards
  int app_b_case = 0;              // 1-4, 0 when the procedure did not run
  BigInt delta;
  std::int64_t d_obs = 0, d_delta = 0, radius = 0;  // radius = d_obs + d_delta + 1
  std::uint64_t box_configurations = 0;              // explored inside S(radius)
  std::uint64_t candidates = 0;                      // first/last configurations outside
  std::uint64_t residue_nodes = 0;
  double seconds = 0;
};

// Finite guards only (InputError naming `where` otherwise).
FourVecResult reach_fourvec(const Machine& machine, const Guards& guards, UturnPaths& uturn,
                            const Configuration& from, const Configuration& to, const std::string& where = "guards");
// Guards and involution from the machine file (its "guards" and "uturn" keys, or the search of
// automata/uturn.hpp when "uturn" is absent); `where` names the file.
FourVecResult reach_fourvec(const Machine& machine, const Configuration& from, const Configuration& to,
                            const std::string& where);
support::Json fourvec_result_to_json(const Machine& machine, const FourVecResult& result);

// The exact bounding box [x0, x1] x [y0, y1] of every configuration a compressed path visits.
struct Box {
  BigInt x0, x1, y0, y1;
};
Box witness_bounding_box(const Machine& machine, const Configuration& source, const Witness& witness);

}  // namespace footlab::automata
