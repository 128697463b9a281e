#pragma once
// The continuous footprint planning problem of §6.2–6.5: circular feet of diameter d_F, the
// regions E_L and E_R (h, r), the object Φ — a disk of radius r/2 with an open stripe of width h
// removed — with its left and right parts Φ_L, Φ_R and the homothety parameter δ of Fig. 6.11,
// step feasibility (Def. 6.2.2, Def. 6.5.1) and weak collision-freeness (Def. 6.2.3).
//
// Exactness: positions are doubles taken as exact rationals; an orientation θ stands for the
// exact rational direction u = (cos θ, sin θ) as rounded to doubles, and every inequality below
// is decided with GMP after clearing the norm |u| (sign test, then squares). No tolerance.
// The thesis's E_L has a sign typo (docs/flea-phi.md); we use the mirror image of E_R.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/environment.hpp"
#include "geometry/rational.hpp"
#include "geometry/vec2.hpp"

namespace footlab::geometry {

struct PhiParams {
  Rational r = Rational(1), h = Rational(3, 10), foot_diameter = Rational(1, 5);
  double r_d() const { return to_double(r); }
  double h_d() const { return to_double(h); }
};

struct FootPose {
  Vec2 p;
  double theta = 0;
};

struct Stance {
  FootPose left, right;
};

// (x, y, θ, δ); δ = 0 for Theorem 6.2.1.
struct PhiConfig {
  Vec2 c;
  double theta = 0;
  double delta = 0;
};

enum class Part { left, right };

// E_R(left) ∋ p: sinθ(x'-x) - cosθ(y'-y) >= h and |p - left| <= r (strict: interior, §6.5).
bool in_E_R(const PhiParams& params, const FootPose& left, Vec2 p, bool strict = false);
// E_L(right) ∋ p: -sinθ(x'-x) + cosθ(y'-y) >= h and |p - right| <= r.
bool in_E_L(const PhiParams& params, const FootPose& right, Vec2 p, bool strict = false);
// p ∈ Φ_L / Φ_R of the configuration: |p - c| <= (1∓δ) r/2 and ±n·(p - c) >= (1∓δ) h/2, n the
// left normal of θ (Fig. 6.5; Fig. 6.11 for δ).
bool in_part(const PhiParams& params, const PhiConfig& config, Part part, Vec2 p);
// Floating-point depth of p in a part: its distance to the part's complement (negative outside).
double part_depth(const PhiParams& params, const PhiConfig& config, Part part, Vec2 p);

// Additional stance constraints (Def. 6.2.2 point 5): each must have the μ-property.
using StanceConstraint = std::function<bool(const Stance&)>;
// The angle between the feet's directions is at most arccos(cos_bound) (cos_bound in [0, 1)):
// the μ-property holds with μ = arccos(cos_bound). Decided exactly.
StanceConstraint relative_orientation_at_most(Rational cos_bound);

struct SteppingModel {
  PhiParams params;
  std::vector<StanceConstraint> constraints;
  bool interior = false;  // Def. 6.5.1 (open E sets, no point 6) instead of Def. 6.2.2
};

// A stance is acceptable: right ∈ E_R(left), left ∈ E_L(right), and every constraint.
bool stance_acceptable(const SteppingModel& model, const Stance& stance);

// The step from stance `a` to stance `b` (exactly one foot moves; the other, the support,
// keeps its pose). Def. 6.2.2 needs a witness configuration for point 6; Def. 6.5.1 does not.
// Returns an empty string when feasible, else the first violated point.
std::string why_step_infeasible(const SteppingModel& model, const Stance& a, const Stance& b,
                                const std::optional<PhiConfig>& witness);

// Both feet's disks (diameter d_F) meet no obstacle, boundary included.
bool stance_collision_free(const Environment& env, const PhiParams& params, const Stance& s);

// A plan: stances s_0..s_m and, for Def. 6.2.2, the witness of each step s_{k-1} -> s_k.
struct StepPlan {
  std::vector<Stance> stances;
  std::vector<PhiConfig> witnesses;  // size m for Def. 6.2.2, empty for Def. 6.5.1
};
// Empty string iff every step is feasible and every stance collision-free.
std::string check_step_plan(const Environment& env, const SteppingModel& model, const StepPlan& plan);

// A Φ path: a polyline in R² × SO(2) × (-1, 1), linearly interpolated (θ unwrapped), with for
// each segment k a pair of witness feet (l_k, r_k) that stays in Φ_L / Φ_R along the whole
// segment. The certificate works in Φ's normalized frame b(t) = R(-θ(t)) (p - c(t)) / s(t)
// (s = 1 ∓ δ the part's homothety ratio), where the parts are fixed sets: b moves by at most
// (|Δc| + |p - c₀| |Δθ|) / s_min + |p - c₀| |1/s₁ - 1/s₀| along the segment, so a witness whose
// normalized depth at the first vertex exceeds that bound stays inside. With the witnesses'
// foot disks free (exact), every configuration of the segment is weakly collision-free
// (Def. 6.2.3).
struct PhiPath {
  std::vector<PhiConfig> configs;
  std::vector<std::pair<Vec2, Vec2>> witnesses;  // one per segment
};
// Bound on how far any point of Φ moves along a segment (used to resample paths).
double motion_bound(const PhiParams& params, const PhiConfig& a, const PhiConfig& b);
// The certificate for one witness foot p in `part` along the segment a -> b (floating point
// with a 1% + 1e-9 safety margin).
bool witness_holds(const PhiParams& params, const PhiConfig& a, const PhiConfig& b, Part part, Vec2 p);
// Empty string iff the certificate holds for every segment.
std::string check_phi_path(const Environment& env, const PhiParams& params, const PhiPath& path);

// Outline of a part, for figures.
std::vector<Vec2> part_outline(const PhiParams& params, const PhiConfig& config, Part part, int samples = 48);

}  // namespace footlab::geometry
