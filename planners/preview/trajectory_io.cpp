#include "planners/preview/trajectory_io.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace footlab::planners::preview {

void write_trajectory_csv(const std::filesystem::path& path, const robot::Robot& robot, const PreviewWalk& walk) {
  std::vector<std::string> columns = wpg::trajectory_columns();
  columns.emplace_back("zmp_ref_x");
  columns.emplace_back("zmp_ref_y");
  support::CsvTable table(columns);
  for (std::size_t k = 0; k < walk.samples.size(); ++k) {
    std::vector<support::CsvTable::Cell> row = wpg::trajectory_row(robot, walk.samples[k]);
    row.emplace_back(walk.zmp_reference[k].x());
    row.emplace_back(walk.zmp_reference[k].y());
    table.add_row(std::move(row));
  }
  table.write(path);
}

TrackingError tracking_error(const PreviewWalk& walk) {
  TrackingError e;
  for (std::size_t k = 0; k < walk.samples.size(); ++k) {
    const double d = (walk.samples[k].state.zmp - walk.zmp_reference[k]).norm();
    e.max = std::max(e.max, d);
    e.rms += d * d;
  }
  e.rms = std::sqrt(e.rms / static_cast<double>(walk.samples.size()));
  return e;
}

support::Json trajectory_json(const robot::Robot& robot, const PreviewGenerator& generator,
                              const wpg::StepsFile& steps, const PreviewWalk& walk) {
  const PreviewParameters& P = generator.parameters();
  const PreviewGains& g = generator.controller().gains();
  support::Json steps_list = support::Json::array();
  for (const Placement& p : steps.steps) steps_list.push_back({p.x, p.y, p.yaw * 180 / std::numbers::pi});
  const TrackingError e = tracking_error(walk);
  return {{"generator", "preview control (Kajita et al. 2003)"},
          {"z_c", robot.gait.z_c},
          {"g", robot.gait.g},
          {"dt", P.dt},
          {"preview",
           {{"horizon_s", P.weights.horizon},
            {"horizon_samples", generator.controller().horizon_samples()},
            {"Qe", P.weights.Qe},
            {"R", P.weights.R},
            {"K", {g.K(0), g.K(1), g.K(2)}},
            {"f_first", g.f.front()},
            {"f_last", g.f.back()},
            {"riccati_residual", g.riccati_residual}}},
          {"timing",
           {{"single_support_s", P.timing.single_support},
            {"double_support_s", P.timing.double_support},
            {"initial_hold_s", P.timing.initial_hold},
            {"final_hold_s", P.timing.final_hold},
            {"step_height_m", P.timing.step_height},
            {"lift_fraction", P.timing.lift_fraction}}},
          {"duration_s", walk.timeline.duration()},
          {"samples", walk.samples.size()},
          {"all_reachable", walk.all_reachable},
          {"zmp_tracking_error_m", {{"max", e.max}, {"rms", e.rms}}},
          {"first_support", robot::to_string(steps.first_support)},
          {"steps", steps_list},
          {"robot", robot.to_json()}};
}

}  // namespace footlab::planners::preview

namespace footlab::planners::preview {

support::Json execution_json(const robot::Robot& robot, const ExecutionGenerator& generator, const wpg::StepsFile& steps,
                             const Execution& walk) {
  const ExecutionParameters& P = generator.parameters();
  const ExecutionTiming& T = P.timing;
  support::Json steps_list = support::Json::array();
  for (std::size_t k = 0; k < steps.steps.size(); ++k) {
    const Placement& p = steps.steps[k];
    steps_list.push_back({p.x, p.y, p.yaw * 180 / std::numbers::pi, swing_height(robot, steps, k)});
  }
  double max_error = 0;
  for (std::size_t k = 0; k < walk.samples.size(); ++k)
    max_error = std::max(max_error, (walk.samples[k].state.zmp - walk.zmp_reference[k]).norm());
  return {{"generator", "preview"},
          {"method", "cart-table preview control (Kajita et al. 2003) of the steps' ZMP reference"},
          {"z_c", robot.gait.z_c},
          {"g", robot.gait.g},
          {"dt", P.dt},
          {"preview", {{"horizon_s", P.weights.horizon}, {"Qe", P.weights.Qe}, {"R", P.weights.R}, {"soft_start_s", P.soft_start}}},
          {"timing",
           {{"single_support_s", T.single_support},
            {"double_support_s", T.double_support},
            {"first_descent_s", T.first_descent},
            {"final_rise_s", T.final_rise},
            {"settle_s", T.settle},
            {"rise_s", T.rise}}},
          {"lengthened_s", walk.lengthened},
          {"waist_z_m", walk.waist_z},
          {"waist_drop_m", walk.waist_drop},
          {"pendulum_height_m", walk.cart_height},
          {"duration_s", walk.duration},
          {"seconds_per_step", walk.seconds_per_step(steps.steps.size())},
          {"samples", walk.samples.size()},
          {"all_reachable", walk.all_reachable},
          {"zmp_tracking_error_max_m", max_error},
          {"first_support", robot::to_string(steps.first_support)},
          {"steps", steps_list},
          {"final_swing_height", swing_height(robot, steps, steps.steps.size())},
          {"robot", robot.to_json()}};
}

}  // namespace footlab::planners::preview
