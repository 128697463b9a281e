#pragma once
// The swept-volume approximations of §5.1.2: for every transition z of the (left) model, the sign
// of C_z (swept_direct.hpp) approximated by Algorithm 1 of Ch. 3 over a 3D box that bounds the
// swept volume, compiled into the fast evaluator of planners/approx. V_z(p) > 0 if and only if p
// is outside the approximated volume; outside the box V_z is a positive constant (a lower bound
// of C_z there). The right-support volumes are the mirror images y -> -y of the left ones.
//
// Points are in the frame of the support foot at the start of the transition.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "planners/approx/compiled.hpp"
#include "planners/approx/render.hpp"
#include "planners/discrete/swept_direct.hpp"
#include "planners/discrete/swept_mesh.hpp"
#include "support/parallel.hpp"
#include "support/json.hpp"

namespace footlab::planners::discrete {

struct SweptBuildOptions {
  std::size_t samples = 60000;        // evaluations of C_z per volume (the budget of Algorithm 1)
  bool coarse = false;                // use the coarse_ settings instead: a quick build of every volume
  std::size_t coarse_samples = 12000;
  double margin = kThesisMargin;      // m (§5.1.2: 1 cm)
  double padding = 0.03;              // m: the box is the bodies' bounding box grown by this
  double trajectory_dt = 0;           // s; <= 0: the robot's gait.sample_dt (5 ms)
  bool meshes = true;                 // mesh each zero level (swept_mesh.hpp) while building
  MeshOptions mesh;
  MeshOptions coarse_mesh{0.06, 0.012, 25, 0.08};
  std::uint64_t seed = 1;             // volume i uses derive_seed(seed, i)
  int jobs = 1;
  bool progress = false;
  // When not empty: finished volumes are appended to this file as they complete, and a build
  // with the same inputs started again skips them (resuming after a kill). Removed at the end.
  std::filesystem::path journal;
  // When set: the volumes are built by it (for example on the ranks of an MPI job) instead of on
  // `jobs` threads here; the result is the same. On a process that only computed, build returns
  // no volumes.
  support::ItemDistributor distributor;
  std::string model_name = "model";   // names the model in errors ("MODEL.json: left[3]: ...")

  std::size_t effective_samples() const { return coarse ? coarse_samples : samples; }
  const MeshOptions& effective_mesh() const { return coarse ? coarse_mesh : mesh; }
};

// Axis-aligned box in a support foot's frame.
struct Box3 {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  bool contains(const Eigen::Vector3d& p) const {
    return p.x() >= lo.x() && p.x() <= hi.x() && p.y() >= lo.y() && p.y() <= hi.y() && p.z() >= lo.z() &&
           p.z() <= hi.z();
  }
  Box3 mirrored() const { return {{lo.x(), -hi.y(), lo.z()}, {hi.x(), -lo.y(), hi.z()}}; }
};

struct SweptVolume {
  wpg::Placement step;                       // the left-support transition (yaw in radians)
  Box3 box;                                  // where the approximation lives (left frame)
  double outside_value = 0;                  // V_z outside the box: padding - margin > 0
  approx::CompiledApproximation approximation;
  approx::Mesh mesh;                         // the zero level (empty if not meshed)
  std::size_t samples = 0;                   // evaluations of C_z used
  double build_seconds = 0;                  // thread CPU time of the approximation
  SwingHeights heights;                      // of the transition's swings (0: the gait's via_z)

  // V_z at p in the left support foot's frame.
  double value(const Eigen::Vector3d& p) const {
    if (!box.contains(p)) return outside_value;
    // Padded to 4: the evaluator's dispatch on the dimension also has a 4-dimensional descent,
    // never taken here, which the compiler would otherwise see read past a 3-vector.
    const double x[4] = {p.x(), p.y(), p.z(), 0};
    return approximation.evaluate(x);
  }
};

// The approximation of one volume (deterministic for a given seed).
SweptVolume build_volume(const robot::Robot& robot, const wpg::Placement& step, const SweptBuildOptions& options,
                         std::uint64_t seed, const std::string& where = "transition", SwingHeights heights = {});

// The mirror image y -> -y of a left-support mesh: the right-support one (§5.1.1's symmetry).
approx::Mesh mirrored(approx::Mesh mesh);

class SweptVolumes {
 public:
  // Builds every volume of `left_model` (the left-support transitions) on options.jobs threads.
  static SweptVolumes build(const robot::Robot& robot, const std::vector<wpg::Placement>& left_model,
                            const SweptBuildOptions& options);
  // The same for a model whose transitions swing at several heights: one volume per transition.
  static SweptVolumes build(const robot::Robot& robot, const TransitionModel& model, const SweptBuildOptions& options);
  // The checksummed file (docs/formats-swept.md); InputError naming the file if it is not a
  // footlab swept-volume file, truncated or altered.
  static SweptVolumes load(const std::filesystem::path& path);
  void save(const std::filesystem::path& path) const;  // atomic

  std::size_t size() const { return volumes_.size(); }
  const SweptVolume& volume(std::size_t i) const { return volumes_[i]; }
  // Transition i for a `support` foot, in that foot's frame: (x, y, yaw) or (x, -y, -yaw).
  wpg::Placement transition(std::size_t i, Side support = Side::left) const;
  std::vector<wpg::Placement> transitions(Side support = Side::left) const;
  // The transitions with their swing heights (the planners' model of these volumes).
  TransitionModel model() const;
  // The box bounding volume i for a `support` foot (mirrored for the right foot).
  Box3 bounds(std::size_t i, Side support = Side::left) const {
    return support == Side::left ? volumes_[i].box : volumes_[i].box.mirrored();
  }
  // V_z(p) of transition i from a `support` foot, p in that foot's frame; > 0: outside.
  double value(std::size_t i, const Eigen::Vector3d& p, Side support = Side::left) const {
    return volumes_[i].value(to_left_frame(p, support));
  }
  bool inside(std::size_t i, const Eigen::Vector3d& p, Side support = Side::left) const {
    return value(i, p, support) <= 0;
  }
  // The zero-level mesh of transition i for a `support` foot (mirrored and with its triangles
  // reoriented for the right foot); meshed now when the volumes were built without meshes, with
  // the mesh options of their build (the default ones for volumes loaded from a file).
  approx::Mesh mesh(std::size_t i, Side support = Side::left) const;

  double margin() const { return margin_; }
  double trajectory_dt() const { return trajectory_dt_; }
  std::uint64_t seed() const { return seed_; }
  std::size_t samples_per_volume() const { return samples_per_volume_; }
  const support::Json& robot_summary() const { return robot_; }
  // The direct C_z of transition i (recomputed from the robot; the robot must be the one the
  // volumes were built from).
  SweptDistance direct(const robot::Robot& robot, std::size_t i) const;
  // Provenance for --json outputs: counts, margin, samples, robot, build time.
  support::Json summary() const;
  // Volumes that the last build read from its journal instead of building them.
  std::size_t resumed_volumes() const { return resumed_; }

 private:
  std::vector<SweptVolume> volumes_;
  double margin_ = kThesisMargin, trajectory_dt_ = 0;
  std::uint64_t seed_ = 1;
  std::size_t samples_per_volume_ = 0;
  support::Json robot_ = support::Json::object();
  std::size_t resumed_ = 0;
  MeshOptions mesh_options_;

  friend std::string serialise(const SweptVolumes& volumes);
  friend SweptVolumes deserialise_volumes(std::string_view bytes, const std::string& where);
};

// The left-support transitions of a MODEL.json written by `footlab wpg transitions` ("left":
// [[x, y, theta_deg], ...]); InputError naming the file and field.
std::vector<wpg::Placement> read_transition_model(const std::filesystem::path& path);
// The same with the swing heights: "swings" of a MODEL.json written with --swing-heights (every
// kept height pair), or every transition of "left" at the robot's via_z.
TransitionModel read_swing_model(const std::filesystem::path& path, const robot::Robot& robot);
// The model of §5.1.1 computed in-process (wpg::evaluate_grid on the default grid).
std::vector<wpg::Placement> default_transition_model(const robot::Robot& robot, int jobs, bool progress = false);
// The same at every pair of the gait's swing heights (one height: the model above).
TransitionModel default_swing_model(const robot::Robot& robot, int jobs, bool progress = false);

}  // namespace footlab::planners::discrete
