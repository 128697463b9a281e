#pragma once
// MODEL.json of `footlab wpg transitions` (docs/formats-wpg.md) as the stepping capabilities of
// §2.1, so that the robot's own transition model converts to a 2-counter machine.
//
// The model has one step per transition <Q_s, (x, y, theta), Q_s'> (§5.1.1): from a support foot,
// the swing foot lands at (x, y, theta) in the support foot's frame and becomes the support
// while the old support foot rises to the via-point posture. The raised foot's previous place
// plays no part in the next transition, so the posture of §2.1 reduces to which foot supports:
// postures "L" (left support) and "R" (right support), sequences L -> R from the "left" rows
// and R -> L from the "right" rows. The machine's counters are the support foot's position, its
// states (support side, absolute orientation of the support foot): the left/right alternation
// and the orientation classes. (The thesis composes two steps with the left foot as reference:
// pairs L -> R -> L of our transitions are its sequences.) The walk starts as the planners' do,
// on the left support foot at the origin, facing x.
//
// Rows: the first three numbers [x, y, theta_deg] are read, further columns and unknown fields
// are ignored (the model may grow). Angles: theta_deg, as the shortest decimal that prints the
// double, is rounded to the nearest multiple of delta = `angle_resolution_deg` (default 10^-9
// degree, which only removes the noise of a conversion from radians: -29.999999999999996 is
// -30; 360 / delta must be an integer), ties away from zero, the change recorded per row
// (TwoStepSequence::theta_rounding_deg), then divided by 180 (units of pi, exact). The angles
// kept generate the orientation classes: 24 for multiples of 15 degrees.
#include <filesystem>
#include <optional>

#include "automata/stepping.hpp"

namespace footlab::automata {

SteppingCapabilities stepping_from_model_json(const support::JsonField& root,
                                              std::optional<double> angle_resolution_deg);

// A MODEL.json (an object with "left") or a stepping capabilities file (docs/formats-automata.md).
// InputError naming "--angle-resolution" if one is given for a stepping file (its angles are
// rational already) or is not 360 / n degrees.
SteppingCapabilities read_capabilities(const std::filesystem::path& path, std::optional<double> angle_resolution_deg);

// The shortest decimal of a finite double as an exact rational ("0.05" -> 1/20).
Rational decimal_rational(double value);

}  // namespace footlab::automata
