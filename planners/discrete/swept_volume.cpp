#include "planners/discrete/swept_volume.hpp"

#include <numbers>
#include <sstream>

#include "planners/approx/approximator.hpp"
#include "planners/discrete/swept_format.hpp"
#include "planners/discrete/swept_mesh.hpp"
#include "planners/wpg/transition_model.hpp"
#include "support/error.hpp"
#include "support/parallel.hpp"
#include "support/progress.hpp"
#include "support/rng.hpp"
#include "support/cpu_time.hpp"

namespace footlab::planners::discrete {

namespace {

constexpr double kDeg = std::numbers::pi / 180;


std::string step_text(const wpg::Placement& s) {
  std::ostringstream o;
  o.precision(17);
  o << "(" << s.x << ", " << s.y << ", " << s.yaw / kDeg << " deg)";
  return o.str();
}

}  // namespace

SweptVolume build_volume(const robot::Robot& robot, const wpg::Placement& step, const SweptBuildOptions& options,
                         std::uint64_t seed, const std::string& where, SwingHeights heights) {
  const double start = support::thread_cpu_seconds();
  if (!(options.padding > options.margin))
    throw InputError("padding", "must exceed the margin, so that V_z > 0 on the box's boundary");
  const SweptDistance C(robot, step, options.margin, options.trajectory_dt, where, heights);
  auto [lo, hi] = C.sweep().bounds();
  lo.array() -= options.padding;
  hi.array() += options.padding;
  approx::Box box{{lo.x(), lo.y(), lo.z()}, {hi.x(), hi.y(), hi.z()}};
  // The sampling variant and coin of the swept cube of Fig. 3.3 (docs/approx.md): samples that
  // spill into the neighbouring leaves, positive leaves picked with probability 3/4.
  approx::Parameters p;
  p.variant = approx::SamplingVariant::spill;
  p.positive_probability = 0.75;
  p.seed = seed;
  approx::Approximator a(box, [&C](const double* x) { return C(x); }, approx::Basis::affine(3), p);
  a.run_until(options.effective_samples());
  const approx::CompiledApproximation trained =
      approx::compile(a, approx::Provenance{"C_z of the transition " + step_text(step) + " minus " +
                                            std::to_string(options.margin) + " m"});
  // The training samples are not kept: they are 95% of an approximation's bytes.
  approx::ApproximationData data = trained.data();
  data.sample_points.clear();
  data.sample_values.clear();
  SweptVolume v{step,           Box3{lo, hi}, options.padding - options.margin,
                approx::CompiledApproximation(std::move(data)), {}, a.sample_count(), 0, heights};
  if (options.meshes) v.mesh = mesh_zero_level(v, options.effective_mesh());
  v.build_seconds = support::thread_cpu_seconds() - start;
  return v;
}

SweptVolumes SweptVolumes::build(const robot::Robot& robot, const std::vector<wpg::Placement>& left_model,
                                 const SweptBuildOptions& options) {
  return build(robot, TransitionModel(left_model, robot.gait.via_z), options);
}

SweptVolumes SweptVolumes::build(const robot::Robot& robot, const TransitionModel& model,
                                 const SweptBuildOptions& options) {
  const std::vector<wpg::Placement>& left_model = model.left;
  if (left_model.empty()) throw InputError("model", "no transition");
  if (options.effective_samples() < 100) throw InputError("samples", "at least 100 samples per volume");
  SweptVolumes out;
  out.margin_ = options.margin;
  out.trajectory_dt_ = options.trajectory_dt > 0 ? options.trajectory_dt : robot.gait.sample_dt;
  out.seed_ = options.seed;
  out.samples_per_volume_ = options.effective_samples();
  out.mesh_options_ = options.effective_mesh();
  out.robot_ = robot.to_json();

  std::vector<std::optional<SweptVolume>> built(left_model.size());
  std::unique_ptr<BuildJournal> journal;
  if (!options.journal.empty()) {
    journal = std::make_unique<BuildJournal>(options.journal, build_digest(robot, model, options));
    for (auto& [index, bytes] : journal->finished())
      if (index < built.size()) built[index] = deserialise_volume(bytes, options.journal.string());
  }
  std::size_t done = 0;
  for (const auto& v : built) done += v.has_value();
  support::Progress bar("swept volumes", left_model.size(), options.progress);
  bar.advance(done);
  out.resumed_ = done;
  // Bad input (a transition out of reach) stops the build: its journal, made for these very
  // inputs, cannot serve again and is removed. A kill leaves it for the next run.
  std::vector<std::size_t> todo;
  for (std::size_t i = 0; i < built.size(); ++i)
    if (!built[i]) todo.push_back(i);
  const support::ItemDistributor distribute =
      options.distributor ? options.distributor : support::thread_distributor(options.jobs);
  try {
    // A volume travels as the bytes of its journal entry, so the journal, the threads and the
    // ranks of an MPI job all see the same volume.
    const bool holds_results = distribute(
        todo,
        [&](std::size_t i) {
          return serialise_volume(build_volume(robot, left_model[i], options, support::derive_seed(options.seed, i),
                                               options.model_name + ": left[" + std::to_string(i) + "]",
                                               model.swings[i]));
        },
        [&](std::size_t i, const std::string& bytes) {
          if (journal) journal->append(i, bytes);
          built[i] = deserialise_volume(bytes, "the volume of transition " + std::to_string(i));
          bar.advance();
        });
    if (!holds_results) return SweptVolumes{};
  } catch (...) {
    if (journal) journal->remove();
    throw;
  }
  bar.finish();
  for (auto& v : built) out.volumes_.push_back(std::move(*v));
  if (journal) journal->remove();
  return out;
}

wpg::Placement SweptVolumes::transition(std::size_t i, Side support) const {
  const wpg::Placement& s = volumes_[i].step;
  return support == Side::left ? s : wpg::Placement{s.x, -s.y, -s.yaw};
}

TransitionModel SweptVolumes::model() const {
  std::vector<SwingHeights> heights;
  for (const SweptVolume& v : volumes_) heights.push_back(v.heights);
  return TransitionModel(transitions(Side::left), std::move(heights), robot_["gait"]["via_z"].get<double>());
}

std::vector<wpg::Placement> SweptVolumes::transitions(Side support) const {
  std::vector<wpg::Placement> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(transition(i, support));
  return out;
}

approx::Mesh mirrored(approx::Mesh m) {
  for (auto& v : m.vertices) v[1] = -v[1];
  for (auto& t : m.triangles) std::swap(t[1], t[2]);  // a mirror reverses the orientation
  return m;
}

approx::Mesh SweptVolumes::mesh(std::size_t i, Side support) const {
  approx::Mesh m = volumes_[i].mesh.triangles.empty() ? mesh_zero_level(volumes_[i], mesh_options_) : volumes_[i].mesh;
  return support == Side::right ? mirrored(std::move(m)) : m;
}

SweptDistance SweptVolumes::direct(const robot::Robot& robot, std::size_t i) const {
  return SweptDistance(robot, volumes_[i].step, margin_, trajectory_dt_, "transition " + std::to_string(i),
                       volumes_[i].heights);
}

support::Json SweptVolumes::summary() const {
  double seconds = 0;
  std::size_t leaves = 0, triangles = 0;
  for (const auto& v : volumes_) {
    seconds += v.build_seconds;
    leaves += v.approximation.data().leaf_count();
    triangles += v.mesh.triangles.size();
  }
  return {{"volumes", size()},
          {"margin_m", margin_},
          {"trajectory_dt_s", trajectory_dt_},
          {"samples_per_volume", samples_per_volume_},
          {"seed", seed_},
          {"leaves", leaves},
          {"mesh_triangles", triangles},
          {"build_cpu_seconds", seconds},
          {"robot", robot_}};
}

std::vector<wpg::Placement> read_transition_model(const std::filesystem::path& path) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, support::json_root_name(path));
  const support::JsonField left = root["left"];
  const std::size_t n = left.expect_array(1);
  std::vector<wpg::Placement> out;
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField t = left[i];
    if (t.expect_array() != 3) t.fail("expected [x, y, theta_deg]");
    out.push_back({t[0].as_double(), t[1].as_double(), t[2].as_double() * kDeg});
  }
  return out;
}

TransitionModel read_swing_model(const std::filesystem::path& path, const robot::Robot& robot) {
  const support::Json doc = support::read_json_file(path);
  const support::JsonField root(doc, support::json_root_name(path));
  if (!root.has("swings")) return TransitionModel(read_transition_model(path), robot.gait.via_z);
  const support::JsonField left = root["swings"]["left"];
  const std::size_t n = left.expect_array(1);
  std::vector<wpg::Placement> steps;
  std::vector<SwingHeights> heights;
  for (std::size_t i = 0; i < n; ++i) {
    const support::JsonField t = left[i];
    if (t.expect_array() != 5) t.fail("expected [x, y, theta_deg, down_height, up_height]");
    steps.push_back({t[0].as_double(), t[1].as_double(), t[2].as_double() * kDeg});
    heights.push_back({t[3].as_double(), t[4].as_double()});
    if (!(heights.back().down > 0 && heights.back().up > 0)) t.fail("swing heights must be positive");
  }
  return TransitionModel(std::move(steps), std::move(heights), robot.gait.via_z);
}

TransitionModel default_swing_model(const robot::Robot& robot, int jobs, bool progress) {
  std::vector<wpg::Placement> steps;
  std::vector<SwingHeights> heights;
  for (const wpg::TransitionVerdict& v : wpg::evaluate_grid(robot, wpg::TransitionGrid{}, jobs, progress, true))
    if (v.kept) steps.push_back(v.step), heights.push_back({v.down_height, v.up_height});
  return TransitionModel(std::move(steps), std::move(heights), robot.gait.via_z);
}

std::vector<wpg::Placement> default_transition_model(const robot::Robot& robot, int jobs, bool progress) {
  std::vector<wpg::Placement> out;
  for (const wpg::TransitionVerdict& v : wpg::evaluate_grid(robot, wpg::TransitionGrid{}, jobs, progress))
    if (v.kept) out.push_back(v.step);
  return out;
}

}  // namespace footlab::planners::discrete
