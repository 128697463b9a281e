#pragma once
// Files of the preview-control generator: TRAJ.csv with the columns of `wpg sequence`
// (wpg::trajectory_columns) followed by zmp_ref_x, zmp_ref_y, and TRAJ.json; TRAJ.json of an execution.
#include <filesystem>

#include "planners/preview/execution.hpp"
#include "planners/preview/generator.hpp"
#include "planners/wpg/trajectory_io.hpp"

namespace footlab::planners::preview {

void write_trajectory_csv(const std::filesystem::path& path, const robot::Robot& robot, const PreviewWalk& walk);
// z_c, g, dt, the controller's weights and horizon, the gains' summary, the timing, the input.
support::Json trajectory_json(const robot::Robot& robot, const PreviewGenerator& generator,
                              const wpg::StepsFile& steps, const PreviewWalk& walk);

// Tracking of the reference by the cart-table ZMP: max and RMS of |p - p_ref|.
struct TrackingError {
  double max = 0, rms = 0;
};
TrackingError tracking_error(const PreviewWalk& walk);

}  // namespace footlab::planners::preview


namespace footlab::planners::preview {

// TRAJ.json of an execution (`wpg sequence --generator preview`): the generator, its timing and
// weights, the waist's height, the duration and seconds per step, and the input steps.
support::Json execution_json(const robot::Robot& robot, const ExecutionGenerator& generator, const wpg::StepsFile& steps,
                             const Execution& walk);

}  // namespace footlab::planners::preview
