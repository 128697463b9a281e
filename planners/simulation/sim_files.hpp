#pragma once
// The files of `footlab simulate` (docs/formats-simulation.md): SIM.csv, one row per planned
// sample (then the held posture) with the simulated waist pose, each foot's contact force and
// centre of pressure, the ZMP of the contact forces beside the planned one, and the contacts;
// SIM.json, the verdict with its reasons, the model and the options.
#include <filesystem>

#include "planners/simulation/verdict.hpp"

namespace footlab::planners::simulation {

std::vector<std::string> simulation_columns();
void write_simulation_csv(const std::filesystem::path& path, const SimulationTrace& trace);
support::Json simulation_json(const SimulationModel& model, const SimulationOptions& options,
                              const SimulationTrace& trace, const SimulationVerdict& verdict, const Thresholds& th);

}  // namespace footlab::planners::simulation
