#include "automata/stepping_replay.hpp"

#include <cmath>
#include <numbers>

namespace footlab::automata {

namespace {
Rational mod2(Rational a) {
  while (a >= 2) a -= 2;
  while (a < 0) a += 2;
  return a;
}
}  // namespace

FootstepReplay replay_footsteps(const SteppingCapabilities& caps, const SteppingMachine& sm, const Configuration& source,
                                const Configuration& target, const std::vector<TransitionId>& walk) {
  FootstepReplay r;
  r.steps = walk.size();
  const Machine& m = sm.machine;
  const double rho = sm.resolution;
  const double bound = rho * std::sqrt(0.5) + 1e-9;
  auto fail = [&](std::string why) {
    r.failure = std::move(why);
    return r;
  };
  StateId at = source.state;
  BigInt gx = source.x, gy = source.y;
  // The real walk: the reference foot's pose, in the input's unit, from the source's grid point.
  double px = source.x.get_d() * rho, py = source.y.get_d() * rho;
  for (std::size_t i = 0; i < walk.size(); ++i) {
    if (walk[i] >= m.transition_count() || walk[i] >= sm.sequence.size()) return fail("step " + std::to_string(i) + ": no such transition");
    const Transition& t = m.transition(walk[i]);
    if (t.from != at) return fail("step " + std::to_string(i) + " does not start where the walk is");
    const TwoStepSequence& seq = caps.sequences.at(sm.sequence[walk[i]]);
    if (seq.from != sm.posture.at(at) || seq.to != sm.posture.at(t.to))
      return fail("step " + std::to_string(i) + " (" + seq.label + ") joins the wrong postures");
    if (mod2(sm.theta.at(at) + seq.theta) != sm.theta.at(t.to))
      return fail("step " + std::to_string(i) + " (" + seq.label + ") does not turn by its theta");
    const double phi = std::numbers::pi * sm.theta.at(at).get_d(), c = std::cos(phi), s = std::sin(phi);
    const double X = t.dx.get_d() * rho, Y = t.dy.get_d() * rho;
    // The grid step in the frame of the foot it leaves, against the input's step.
    const double u = c * X + s * Y, v = -s * X + c * Y;
    const double error = std::hypot(u - seq.x, v - seq.y);
    r.max_step_error = std::max(r.max_step_error, error);
    if (error > bound)
      return fail("step " + std::to_string(i) + " (" + seq.label + ") is " + std::to_string(error) +
                  " from the input's, beyond rho / sqrt 2");
    px += c * seq.x - s * seq.y;
    py += s * seq.x + c * seq.y;
    gx += t.dx;
    gy += t.dy;
    at = t.to;
  }
  if (at != target.state || gx != target.x || gy != target.y) return fail("the walk does not end at the target");
  r.drift = std::hypot(px - target.x.get_d() * rho, py - target.y.get_d() * rho);
  r.ok = true;
  return r;
}

}  // namespace footlab::automata
