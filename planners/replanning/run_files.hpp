#pragma once
// The files of `footlab replan` (docs/formats-scene.md): RUN.csv (the executed samples, the
// TRAJ.csv columns of `wpg sequence`, in the scene's frame: the first sample's support foot on
// the start), RUN.json (the
// outcome, the executed landings and one record per event), RUN.svg (the scene at the end with
// the executed footprints and the CoM), RUN.html (a self-contained replay with a time slider) and
// RUN.3d.html beside it (the 3D view of the executed motion, linked from RUN.html).
#include <filesystem>

#include "planners/replanning/loop.hpp"
#include "planners/view/walk_view.hpp"
#include "support/json.hpp"

namespace footlab::planners::replanning {

// World (x, y) of a point of the walk frame (the start's support foot at the origin).
Eigen::Vector2d to_world(const scene::Footprint& start, const Eigen::Vector2d& p);

support::Json run_json(const Run& run, const Scenario& scenario, const RunOptions& options);
void write_run_csv(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario);
void write_run_svg(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                   const Scenario& scenario);
// With `view_link` (the address of the 3D view, relative to the page), a link to it heads the page.
void write_run_html(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                    const Scenario& scenario, const std::string& view_link = "");
// The 3D view of the executed motion (planners/view): the boxes as they are at each time (moved,
// removed, added by the events), the executed footprints, the CoM and ZMP traces; its motion is
// view::motion_of(robot, run.executed, scenario.scene.start).
view::WalkView run_walk_view(const Run& run, const Scenario& scenario);  // refers to scenario.scene
void write_run_view(const std::filesystem::path& path, const robot::Robot& robot, const Run& run,
                    const Scenario& scenario);
// Where `footlab replan --html RUN.html` puts that view: RUN.3d.html beside it.
std::filesystem::path run_view_path(const std::filesystem::path& html);

}  // namespace footlab::planners::replanning
