#pragma once
// The gamepad experiment of §3.5.3, simulated: a stream of requested steps every `period`
// seconds (the objective footprint relative to the support foot and an orientation change),
// each judged by the approximation from the current posture; at each step boundary the robot
// executes the last request judged feasible since the previous boundary (Fig. 3.9), or stands
// for that step period when there is none. The executed steps form a walk for the preview-
// control generator, and each is checked by the true f_sigma (what the thesis could not do).
#include <vector>

#include "planners/approx/compiled.hpp"
#include "planners/feasibility/isolated_step.hpp"

namespace footlab::planners::feasibility {

// A request in the frame of the support foot, written for a left swing foot (the thesis's
// frame, Fig. 3.5); for a right swing foot it is mirrored (y -> -y, yaw -> -yaw).
struct Request {
  double x = 0, y = 0.19, yaw = 0;  // m, m, rad
};

struct Stream {
  double period = 0.02;       // s between requests (20 ms, §3.5.3)
  double step_period = 0.8;   // s between step boundaries (the generator's single + double support)
  std::vector<Request> requests;
};
Stream read_stream(const std::string& path);  // STREAM.json; InputError naming the field
// A scripted user: the two axes swept slowly (forward within +-0.22 m, lateral 0.165 to 0.285 m,
// turning within +-5 degrees), with jitter, from `seed`: `seconds` of requests.
Stream scripted_stream(double seconds, std::uint64_t seed);
support::Json stream_json(const Stream& stream);

struct ExecutedStep {
  double t = 0;          // the boundary at which it starts
  StepGeometry step;     // in the stable foot's frame, mirrored to a left swing foot
  Placement request;     // as requested (STEPS form: in the support foot's frame, actual side)
  bool left_swing = true;
  double approximation = 0;  // its value when judged
  wpg::Feasibility truth;    // the true f_sigma of the isolated step
};

struct SteerResult {
  std::size_t requests = 0, judged_feasible = 0, out_of_domain = 0, idle_periods = 0;
  std::vector<ExecutedStep> steps;
  std::size_t infeasible_executed() const;
  support::Json to_json() const;
};

SteerResult steer(const approx::CompiledApproximation& approximation, const StepEvaluator& evaluator,
                  const Stream& stream, int jobs);

}  // namespace footlab::planners::feasibility
