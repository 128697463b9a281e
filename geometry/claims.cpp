#include "geometry/claims.hpp"

namespace footlab::geometry {

std::vector<support::Claim> claims() {
  return {
      {"flea-greedy", "§6.1, Fig. 6.2", "flea planning: shortest disk path + greedy jumps",
       "The shortest weakly collision-free path of the disk of diameter l_max, converted greedily "
       "into jumps, gives close-to-optimal flea plans in practice (sub-optimality bound left open).",
       run_flea_greedy},
      {"thm-6.2.1", "§6.2–6.5, Thm 6.2.1, Thm 6.5.1, Lemma 6.4.1",
       "steps <-> weakly collision-free Φ paths",
       "A collision-free sequence of feasible steps exists iff a continuous weakly collision-free "
       "path of Φ exists (Thm 6.2.1, Def. 6.2.2; Thm 6.5.1 with δ, Def. 6.5.1); both directions "
       "are constructive (§6.3, §6.4).",
       run_thm_6_2_1},
  };
}

}  // namespace footlab::geometry
