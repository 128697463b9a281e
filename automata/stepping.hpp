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
};

struct SteppingCapabilities {
  std::vector<Posture> postures;
  std::vector<TwoStepSequence> sequences;
  std::size_t initial_posture = 0;
  Rational initial_theta = 0;  // absolute orientation of the left foot at the start, units of pi
};

SteppingCapabilities stepping_from_json(const support::JsonField& root);
SteppingCapabilities read_stepping(const std::filesystem::path& path);

struct SteppingMachine {
  Machine machine;                     // states named "<posture>@<theta>" (theta in units of pi)
  std::vector<double> snapping_error;  // per transition, in the input's length unit
  double max_snapping_error = 0;
  double resolution = 0;
};

// InputError naming "--resolution" unless rho > 0.
SteppingMachine stepping_to_machine(const SteppingCapabilities& capabilities, double resolution);

// Angle in units of pi: "p/q", "p" or a JSON integer; reduced to [0, 2).
Rational parse_angle(const support::JsonField& field);
std::string format_angle(const Rational& theta);  // "0", "1/2", "3/2"

}  // namespace footlab::automata
