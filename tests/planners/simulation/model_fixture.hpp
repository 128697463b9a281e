#pragma once
// The robot file's robot and its simulation model, loaded once for the simulation tests.
#include "planners/robot/body.hpp"
#include "planners/simulation/model.hpp"

namespace footlab::planners::simulation::fixture {

inline const robot::Robot& hrp2() { return robot::default_robot(); }
inline const SimulationModel& model() {
  static const SimulationModel m = load_simulation_model(robot::default_robot_path());
  return m;
}

}  // namespace footlab::planners::simulation::fixture
