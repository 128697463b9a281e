#pragma once
// §2.1: discrete stepping capabilities -> 2-counter machine.
// A posture is the position (u, v) and orientation psi of the right foot relative to the left
// foot; a sequence of two steps goes from one posture to another while the left foot moves by
// (x, y, theta) in its own initial frame, theta a rational multiple of pi. The machine's states
// are the reachable pairs (posture, absolute orientation of the left foot) — finite, since the
// rational angles generate a finite subgroup of the circle — and its transitions are the
// displacements rotated into the absolute frame and snapped to the grid of resolution rho.
//
// Snapping (after Tate's grid construction, Fig. 2.3): each transition's rotated displacement
// (X, Y) is replaced by rho * (round(X / rho), round(Y / rho)), rounding to the nearest integer
// with ties away from zero. Snapping is per transition, never per accumulated position, so every
// reachable position lies on the grid; the largest per-step change ||(X, Y) - snapped|| (at most
// rho / sqrt 2) is reported, and the feasibility regions being continuous is what makes the
// snapped steps admissible (docs/automata.md). Angles are exact rationals (GMP), so the set of
// states is computed exactly; only cos/sin are evaluated in long double.
// Input format: docs/formats-automata.md.
#include <filesystem>
#include <string>
#include <vector>

#include <gmpxx.h>

#include "automata/machine.hpp"

namespace footlab::automata {

using Rational = mpq_class;

struct Posture {
  std::string name;
  double u = 0, v = 0;  // right foot relative to the left foot (informative)
  Rational psi;         // right foot orientation relative to the left foot, in units of pi
};

struct TwoStepSequence {
  std::size_t from = 0, to = 0;  // posture indices
  double x = 0, y = 0;           // left foot displacement in its initial frame
  Rational theta;                // left foot rotation, in units of pi
  std::string label;             // where it comes from in the input ("sequences[3]", "left[12]")
  double theta_rounding_deg = 0; // |theta - the input's angle| when angles were rounded (degrees)
};

struct SteppingCapabilities {
  std::vector<Posture> postures;
  std::vector<TwoStepSequence> sequences;
  std::size_t initial_posture = 0;
  Rational initial_theta = 0;  // absolute orientation of the left foot at the start, units of pi
  std::string source = "stepping";  // "stepping" (this file format) or "wpg-model" (stepping_model.hpp)
};

SteppingCapabilities stepping_from_json(const support::JsonField& root);
SteppingCapabilities read_stepping(const std::filesystem::path& path);

struct SteppingMachine {
  // States named "<posture>@<theta>" (theta in units of pi). T is a set: sequences that snap to
  // the same (q, x, y, q') give one transition. `machine.uturn` is the half turn
  // (posture, theta) -> (posture, theta + 1) of Def. 2.2.4 (the rotation by 180 degrees about the
  // reference foot) when every state's image is a state; conditions 1-3 are not checked here.
  Machine machine;
  std::vector<std::size_t> posture;    // per state
  std::vector<Rational> theta;         // per state: the reference foot's absolute orientation (units of pi)
  std::vector<double> snapping_error;  // per transition, in the input's length unit
  std::vector<std::size_t> sequence;   // per transition: the first sequence that gave it
  std::size_t merged = 0;              // sequence applications that repeated a transition
  double max_snapping_error = 0;
  double resolution = 0;
};

// InputError naming "--resolution" unless rho > 0; InputError naming `angles_where` when the
// orientations generate more than `max_states` states (angles with large denominators).
SteppingMachine stepping_to_machine(const SteppingCapabilities& capabilities, double resolution,
                                    std::size_t max_states = 100'000,
                                    const std::string& angles_where = "theta");

// Angle in units of pi: "p/q", "p" or a JSON integer; reduced to [0, 2).
Rational parse_angle(const support::JsonField& field);
std::string format_angle(const Rational& theta);  // "0", "1/2", "3/2"

}  // namespace footlab::automata
