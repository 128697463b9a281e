#pragma once
// The files of `footlab replan` (docs/formats-scene.md): RUN.csv (the executed samples, the
// TRAJ.csv columns of `wpg sequence`, in the scene's frame: the first sample's support foot on
// the start), RUN.json (the
// outcome, the executed landings and one record per event), RUN.svg (the scene at the end with
// the executed footprints and the CoM) and RUN.html (a self-contained replay with a time slider).
#include <filesystem>

#include "planners/replanning/loop.hpp"
#include "support/json.hpp"

namespace footlab::planners::replanning {

// World (x, y) of a point of the walk frame (the start's support foot at the origin).
Eigen::Vector2d to_world(const scene::Footprint& start, const Eigen::Vector2d& p);

support::Json run_json(const Run& run, const Scenario& scenario, const RunOptions& options);
void write_run_csv(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario);
void write_run_svg(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario);
void write_run_html(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                    const Scenario& scenario);

}  // namespace footlab::planners::replanning
