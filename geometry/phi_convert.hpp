#pragma once
// The two directions of Theorem 6.2.1 (and 6.5.1 with δ) as algorithms.
//  (a) §6.3: feasible collision-free steps -> a weakly collision-free Φ path through the
//      steps' configurations; between consecutive configurations, Φ moves so that the two feet
//      shared by both stay in Φ_L and Φ_R (Fig. 6.8): seen from Φ, the segment AB slides its
//      pivot to the vertical axis, turns upright, (δ changes), and reverses the same for the next
//      configuration.
//  (b) §6.4 with Lemma 6.4.1: a weakly collision-free Φ path -> feasible collision-free steps:
//      sample the path so consecutive configurations overlap, pick free feet in the overlaps of
//      the parts, and join consecutive stances by the Lemma's steps (turn both feet to Φ's
//      orientation in small turns, then move the left and the right foot).
#include <optional>
#include <string>

#include "geometry/phi.hpp"

namespace footlab::geometry {

// Thm 6.5.1: a configuration of Φ holding the three feet of a Def. 6.5.1 step, found as Φ with
// δ close to ±1 (the support's part shrinks to a point near the support foot, the other part
// grows to E_R / E_L of it). Empty if none is found for 2^-30 <= 1 - |δ| <= 2^-6.
std::optional<PhiConfig> homothety_witness(const SteppingModel& model, const Stance& a, const Stance& b);

struct ToPathOptions {
  int samples_per_phase = 16;  // doubled (up to 512) until the path's certificate holds
};
// (a). Def. 6.2.2 plans carry their witnesses; Def. 6.5.1 plans get them from
// homothety_witness. The result is checked with check_phi_path before it is returned;
// `failure` says what went wrong otherwise.
struct ToPathResult {
  PhiPath path;
  std::string failure;  // empty on success
};
ToPathResult steps_to_phi_path(const Environment& env, const SteppingModel& model, const StepPlan& plan,
                               const ToPathOptions& options = {});

struct ToStepsOptions {
  double max_motion = 0;    // resampling bound on how far Φ moves between samples (default r/16)
  double max_turn = 0.25;   // largest change of a foot's orientation in one turning step (< μ)
  int max_refinements = 6;  // halvings of a segment when its overlaps hold no free foot
};
struct ToStepsResult {
  StepPlan plan;
  std::string failure;  // empty on success
  std::size_t samples = 0;
};
// (b). The plan is checked with check_step_plan before it is returned.
ToStepsResult phi_path_to_steps(const Environment& env, const SteppingModel& model, const PhiPath& path,
                                const Stance& start, const Stance& goal, const ToStepsOptions& options = {});

// Finds witness feet for every segment of a Φ path (subdividing segments where needed, up to
// `max_refinements` halvings): the certificate of check_phi_path. Empty `failure` on success.
struct CertifyResult {
  PhiPath path;
  std::string failure;
};
CertifyResult certify_phi_path(const Environment& env, const PhiParams& params, std::vector<PhiConfig> configs,
                               int max_refinements = 8);

// A free foot position in the given part of both configurations (exactly checked), the one of
// largest depth among a grid of candidates; with `whole_segment`, one that stays in the part
// along the whole segment a -> b (witness_holds). Empty if none.
std::optional<Vec2> free_foot_in_both(const Environment& env, const PhiParams& params, const PhiConfig& a,
                                      const PhiConfig& b, Part part, bool whole_segment = false);

}  // namespace footlab::geometry
