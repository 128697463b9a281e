// Claims swept-volume-query and swept-volume-offline (§5.1.2).
#include "planners/discrete/swept_claims.hpp"

#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "planners/discrete/swept_baselines.hpp"
#include "planners/discrete/swept_render.hpp"
#include "planners/discrete/swept_volume.hpp"
#include "support/csv.hpp"
#include "support/rng.hpp"
#include "support/text.hpp"
#include "support/cpu_time.hpp"

namespace footlab::planners::discrete {

namespace {

using support::ClaimContext;
using support::ClaimResult;
using support::Verdict;

constexpr double kDeg = std::numbers::pi / 180;
constexpr double kThesisQuerySeconds = 4e-6;   // §5.1.2: "done in 4 µs"
constexpr double kThesisSpeedup = 2000;        // "about 2,000 times faster"
constexpr double kThesisBuildSeconds = 48 * 3600.0;  // "a bit less than 48 hours"
constexpr double kNearBand = 0.02;             // m: |C_z| below this is "near the surface"


std::string percent(double share) { return support::format_measured(100 * share) + "%"; }

Eigen::Vector3d uniform_in(support::Rng& rng, const Box3& b, double grow) {
  Eigen::Vector3d p;
  for (int k = 0; k < 3; ++k) p[k] = rng.uniform(b.lo[k] - grow, b.hi[k] + grow);
  return p;
}

// A point inside one of the bodies of the sweep (a point of the legs at some sample).
Eigen::Vector3d body_point(support::Rng& rng, const LowerLegSweep& s) {
  const std::size_t n = s.shins.size() + s.feet.size();
  const std::size_t i = rng.below(n);
  if (i < s.shins.size()) {
    const auto& c = s.shins[i];
    const Eigen::Vector3d axis = (c.b - c.a).normalized();
    const Eigen::Vector3d u = axis.unitOrthogonal(), w = axis.cross(u);
    const double r = c.radius * std::sqrt(rng.uniform()), a = rng.uniform(0, 2 * std::numbers::pi);
    return c.a + rng.uniform() * (c.b - c.a) + r * (std::cos(a) * u + std::sin(a) * w);
  }
  const auto& b = s.feet[i - s.shins.size()];
  Eigen::Vector3d local;
  for (int k = 0; k < 3; ++k) local[k] = rng.uniform(-b.half[k], b.half[k]);
  return b.centre + b.R * local;
}

// Sign agreement of V_z with the direct C_z on one volume.
struct Agreement {
  std::size_t near = 0, near_agree = 0;
  std::size_t near_colliding = 0, false_free = 0;  // C_z <= 0 and V_z > 0: the dangerous error
  std::size_t near_free = 0, false_collision = 0;  // C_z > 0 and V_z <= 0: a step refused
  std::size_t contact = 0, contact_false_free = 0;  // points of the legs themselves
  std::size_t uniform = 0, uniform_wrong = 0;       // uniform points of the box
  void add(const Agreement& o) {
    near += o.near, near_agree += o.near_agree, near_colliding += o.near_colliding, false_free += o.false_free;
    near_free += o.near_free, false_collision += o.false_collision, contact += o.contact;
    contact_false_free += o.contact_false_free, uniform += o.uniform, uniform_wrong += o.uniform_wrong;
  }
};
// Shared between the ranks of `footlab reproduce` under mpirun (support::map_items).
NLOHMANN_DEFINE_TYPE_NON_INTRUSIVE(Agreement, near, near_agree, near_colliding, false_free, near_free, false_collision,
                                   contact, contact_false_free, uniform, uniform_wrong)

Agreement measure_agreement(const SweptVolume& v, const SweptDistance& C, std::size_t near_points,
                            std::size_t other_points, std::uint64_t seed) {
  support::Rng rng(seed);
  Agreement a;
  for (std::size_t attempt = 0; a.near < near_points && attempt < 200 * near_points; ++attempt) {
    const Eigen::Vector3d p = uniform_in(rng, v.box, kNearBand);
    const double c = C(p);
    if (std::abs(c) > kNearBand) continue;
    const bool inside = v.value(p) <= 0;
    ++a.near;
    a.near_agree += (c <= 0) == inside;
    if (c <= 0) ++a.near_colliding, a.false_free += !inside;
    else ++a.near_free, a.false_collision += inside;
  }
  for (std::size_t k = 0; k < other_points; ++k) {
    ++a.contact;
    a.contact_false_free += v.value(body_point(rng, C.sweep())) > 0;
    const Eigen::Vector3d p = uniform_in(rng, v.box, 0);
    ++a.uniform;
    a.uniform_wrong += (C(p) <= 0) != (v.value(p) <= 0);
  }
  return a;
}

std::vector<std::size_t> spread(std::size_t n, std::size_t count) {
  std::vector<std::size_t> out;
  if (count >= n) {
    for (std::size_t i = 0; i < n; ++i) out.push_back(i);
  } else {
    for (std::size_t k = 0; k < count; ++k) out.push_back((2 * k + 1) * n / (2 * count));
  }
  return out;
}

ClaimResult run_query(const ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const std::vector<wpg::Placement> model = default_transition_model(robot, ctx.jobs);
  const std::vector<std::size_t> chosen = spread(model.size(), ctx.quick() ? 8 : model.size());
  std::vector<wpg::Placement> subset;
  for (std::size_t i : chosen) subset.push_back(model[i]);
  SweptBuildOptions options;  // the full budget of samples at both scales; quick uses 8 volumes
  options.meshes = false;
  options.seed = ctx.seed;
  options.jobs = ctx.jobs;
  options.progress = ctx.progress;
  options.distributor = support::shared_distributor(ctx, "swept-volume-query build");
  const SweptVolumes volumes = SweptVolumes::build(robot, subset, options);

  // Accuracy against the direct C_z, volume by volume on ctx.jobs threads.
  const std::size_t near_points = ctx.quick() ? 4000 : 10000, other_points = ctx.quick() ? 2000 : 5000;
  const std::vector<Agreement> per =
      support::map_items<Agreement>(ctx, "swept-volume-query accuracy", volumes.size(), [&](std::size_t i) {
        return measure_agreement(volumes.volume(i), volumes.direct(robot, i), near_points, other_points,
                                 support::derive_seed(ctx.seed, 1000 + i));
      });
  Agreement total;
  for (const Agreement& a : per) total.add(a);

  // Timing on this thread alone, CPU time: the same random points (uniform in each box grown by
  // 2 cm) for the approximation and the baselines.
  const std::vector<std::size_t> timed = spread(volumes.size(), 16);
  const std::size_t queries = ctx.quick() ? 100000 : 400000, direct_points = ctx.quick() ? 100 : 400;
  double query_s = 0, thesis_s = 0, broad_s = 0, ours_direct_s = 0;
  volatile double sink = 0;  // keeps the timed evaluations
  std::size_t query_n = 0, direct_n = 0;
  for (std::size_t i : timed) {
    support::Rng rng(support::derive_seed(ctx.seed, 5000 + i));
    const SweptVolume& v = volumes.volume(i);
    std::vector<Eigen::Vector3d> pts, few;
    for (std::size_t k = 0; k < queries; ++k) pts.push_back(uniform_in(rng, v.box, 0.02));
    few.assign(pts.begin(), pts.begin() + static_cast<std::ptrdiff_t>(direct_points));
    double t0 = support::thread_cpu_seconds();
    for (const auto& p : pts) sink = sink + v.value(p);
    query_s += support::thread_cpu_seconds() - t0;
    query_n += pts.size();
    const SweptDistance C = volumes.direct(robot, i);
    const ThesisDirectDistance thesis(C.sweep(), volumes.margin());
    const BroadphaseDirectDistance broad(C.sweep(), volumes.margin());
    t0 = support::thread_cpu_seconds();
    for (const auto& p : few) sink = sink + thesis(p);
    thesis_s += support::thread_cpu_seconds() - t0;
    t0 = support::thread_cpu_seconds();
    for (const auto& p : few) sink = sink + broad(p);
    broad_s += support::thread_cpu_seconds() - t0;
    t0 = support::thread_cpu_seconds();
    for (const auto& p : few) sink = sink + C(p);
    ours_direct_s += support::thread_cpu_seconds() - t0;
    direct_n += few.size();
  }
  const double query = query_s / static_cast<double>(query_n);
  const double thesis = thesis_s / static_cast<double>(direct_n), broad = broad_s / static_cast<double>(direct_n);
  const double ours_direct = ours_direct_s / static_cast<double>(direct_n);
  const double speedup = thesis / query;

  support::CsvTable csv({"transition", "x_m", "y_m", "theta_deg", "leaves", "near_points", "near_agreement",
                         "false_free_rate", "false_collision_rate", "contact_points", "contact_false_free_rate",
                         "uniform_misclassified"});
  auto rate = [](std::size_t a, std::size_t b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; };
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    const Agreement& a = per[i];
    const wpg::Placement s = volumes.transition(i);
    csv.add_row({static_cast<long long>(chosen[i]), s.x, s.y, s.yaw / kDeg,
                 static_cast<long long>(volumes.volume(i).approximation.data().leaf_count()), static_cast<long long>(a.near),
                 rate(a.near_agree, a.near), rate(a.false_free, a.near_colliding), rate(a.false_collision, a.near_free),
                 static_cast<long long>(a.contact), rate(a.contact_false_free, a.contact), rate(a.uniform_wrong, a.uniform)});
  }
  csv.write(ctx.artifact("swept-volume-query.csv"));

  const double agreement = rate(total.near_agree, total.near), false_free = rate(total.false_free, total.near_colliding);
  const double false_collision = rate(total.false_collision, total.near_free);
  const double contact_ff = rate(total.contact_false_free, total.contact), uniform = rate(total.uniform_wrong, total.uniform);
  ClaimResult r;
  r.artifacts = {"swept-volume-query.csv"};
  const bool fast = query <= kThesisQuerySeconds && speedup >= kThesisSpeedup;
  r.verdict = fast ? Verdict::reproduced : Verdict::deviates;
  if (!fast)
    r.reason = "query " + support::format_measured(query * 1e9) + " ns, " + support::format_measured(speedup) + "x the direct evaluation (thesis: 4 us, 2,000x)";
  r.ours = support::format_measured(query * 1e9) + " ns per query, " + support::format_measured(speedup) + "x the thesis's direct evaluation (" +
           support::format_measured(thesis * 1e6) + " us); near the surfaces " + percent(agreement) + " signs agree, false-free " +
           percent(false_free);
  r.comparisons = {
      {"query time", "4 us", support::format_measured(query * 1e9) + " ns (thread CPU, " + std::to_string(timed.size()) + " volumes)"},
      {"speed-up vs the thesis's direct C_z (distance to every body at every sample)", "about 2,000x",
       support::format_measured(speedup) + "x (direct: " + support::format_measured(thesis * 1e6) + " us with FCL)"},
      {"speed-up vs an FCL broad-phase direct C_z", "-", support::format_measured(broad / query) + "x (broad phase: " + support::format_measured(broad * 1e6) + " us)"},
      {"speed-up vs our pruned closed-form C_z (the build's)", "-",
       support::format_measured(ours_direct / query) + "x (" + support::format_measured(ours_direct * 1e6) + " us)"},
      {"sign agreement, points with |C_z| <= 2 cm", "not reported", percent(agreement) + " of " + std::to_string(total.near)},
      {"false free (C_z <= 0, V_z > 0) near the surfaces", "not reported",
       percent(false_free) + " of " + std::to_string(total.near_colliding) + " colliding points"},
      {"false collision (C_z > 0, V_z <= 0) near the surfaces", "not reported",
       percent(false_collision) + " of " + std::to_string(total.near_free) + " free points"},
      {"false free on points of the legs themselves", "not reported",
       percent(contact_ff) + " of " + std::to_string(total.contact)},
      {"misclassified share of the boxes (uniform points)", "not reported", percent(uniform)},
      {"volumes", "276 (of 600 grid points)", std::to_string(volumes.size()) + " of the " + std::to_string(model.size()) +
                                                   " transitions, " + std::to_string(volumes.samples_per_volume()) +
                                                   " samples each"},
  };
  r.measured = {{"query_ns", query * 1e9},
                {"thesis_direct_us", thesis * 1e6},
                {"broadphase_direct_us", broad * 1e6},
                {"closed_form_direct_us", ours_direct * 1e6},
                {"speedup_vs_thesis_direct", speedup},
                {"speedup_vs_broadphase", broad / query},
                {"near_band_m", kNearBand},
                {"near_points", total.near},
                {"near_agreement", agreement},
                {"false_free_rate", false_free},
                {"false_collision_rate", false_collision},
                {"contact_false_free_rate", contact_ff},
                {"uniform_misclassified", uniform},
                {"volumes", volumes.size()},
                {"model_transitions", model.size()},
                {"samples_per_volume", volumes.samples_per_volume()}};
  r.details =
      "Query: V_z(p) for p uniform in the volume's box grown by 2 cm (the box test, then the compiled tree). The "
      "thesis's direct evaluation is the distance from p to every lower-leg body (2 shins, 2 feet) at every 5 ms "
      "sample of the transition with FCL, one narrow-phase query per body; the broad-phase baseline puts the same "
      "bodies in FCL's dynamic AABB tree. Accuracy: 'near' points are uniform points of the box with |C_z| <= 2 cm; "
      "the false-free rate (the dangerous error: a collision the approximation misses) is given apart from the "
      "agreement, as is the rate on points inside the legs at some sample.";
  return r;
}

ClaimResult run_offline(const ClaimContext& ctx) {
  const robot::Robot& robot = robot::default_robot();
  const std::vector<wpg::Placement> model = default_transition_model(robot, ctx.jobs);
  SweptBuildOptions options;
  options.coarse = ctx.quick();
  options.seed = ctx.seed;
  options.jobs = ctx.jobs;
  options.progress = ctx.progress;
  options.distributor = support::shared_distributor(ctx, "swept-volume-offline build");
  const auto start = std::chrono::steady_clock::now();
  const SweptVolumes volumes = SweptVolumes::build(robot, model, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::vector<Agreement> per =
      support::map_items<Agreement>(ctx, "swept-volume-offline accuracy", volumes.size(), [&](std::size_t i) {
        return measure_agreement(volumes.volume(i), volumes.direct(robot, i), 0, 1000,
                                 support::derive_seed(ctx.seed, 2000 + i));
      });
  Agreement total;
  for (const Agreement& a : per) total.add(a);
  support::CsvTable csv({"transition", "x_m", "y_m", "theta_deg", "samples", "leaves", "mesh_triangles", "cpu_seconds",
                         "uniform_misclassified", "contact_false_free_rate"});
  double cpu = 0;
  std::size_t triangles = 0;
  for (std::size_t i = 0; i < volumes.size(); ++i) {
    const SweptVolume& v = volumes.volume(i);
    cpu += v.build_seconds;
    triangles += v.mesh.triangles.size();
    csv.add_row({static_cast<long long>(i), v.step.x, v.step.y, v.step.yaw / kDeg, static_cast<long long>(v.samples),
                 static_cast<long long>(v.approximation.data().leaf_count()), static_cast<long long>(v.mesh.triangles.size()),
                 v.build_seconds, static_cast<double>(per[i].uniform_wrong) / static_cast<double>(per[i].uniform),
                 static_cast<double>(per[i].contact_false_free) / static_cast<double>(per[i].contact)});
  }
  csv.write(ctx.artifact("swept-volume-offline.csv"));
  std::vector<std::size_t> shown = spread(volumes.size(), 4);
  std::vector<approx::Mesh> meshes;
  for (std::size_t i : shown) meshes.push_back(volumes.mesh(i));
  render_swept_volumes(volumes, shown, meshes, robot, ctx.artifact("swept-volumes-fig-5.3.png"));
  const double uniform = static_cast<double>(total.uniform_wrong) / static_cast<double>(total.uniform);
  const double contact_ff = static_cast<double>(total.contact_false_free) / static_cast<double>(total.contact);

  ClaimResult r;
  r.artifacts = {"swept-volume-offline.csv", "swept-volumes-fig-5.3.png"};
  r.verdict = wall < kThesisBuildSeconds ? Verdict::reproduced : Verdict::deviates;
  if (r.verdict != Verdict::reproduced) r.reason = "the build took longer than the thesis's 48 hours";
  r.ours = std::to_string(volumes.size()) + " volumes in " + support::format_measured(wall) + " s on " + std::to_string(ctx.jobs) +
           " threads (" + support::format_measured(cpu) + " s CPU), " + std::to_string(volumes.samples_per_volume()) + " samples each";
  r.comparisons = {
      {"time to build all the volumes", "a bit less than 48 h (Xeon 2.00 GHz)",
       support::format_measured(wall) + " s wall on " + std::to_string(ctx.jobs) + " threads, " + support::format_measured(cpu) + " s CPU (" +
           support::format_measured(kThesisBuildSeconds / wall) + "x less)"},
      {"our target for the build", "-", "all volumes in <= 300 s on 2 cores"},
      {"volumes", "276", std::to_string(volumes.size()) + " (our transition model)"},
      {"samples of C_z per volume", "not reported", std::to_string(volumes.samples_per_volume())},
      {"misclassified share of the boxes (uniform points)", "not reported", percent(uniform)},
      {"false free on points of the legs themselves", "not reported", percent(contact_ff)},
      {"zero-level meshes", "simplified meshes (§5.4)", std::to_string(triangles) + " triangles in all"},
  };
  r.measured = {{"wall_seconds", wall},    {"cpu_seconds", cpu},   {"jobs", ctx.jobs},
                {"volumes", volumes.size()}, {"samples_per_volume", volumes.samples_per_volume()},
                {"coarse", options.coarse}, {"uniform_misclassified", uniform}, {"contact_false_free_rate", contact_ff},
                {"mesh_triangles", triangles}, {"thesis_seconds", kThesisBuildSeconds}};
  r.details = std::string("Every transition of the model (computed in-process as `wpg transitions` does) gets its "
                          "approximation and its zero-level mesh; ") +
              (ctx.quick() ? "quick scale: the coarse build (12,000 samples per volume, coarser meshes)."
                           : "full scale: the default build (60,000 samples per volume).");
  return r;
}

}  // namespace

std::vector<support::Claim> swept_claims() {
  return {
      {"swept-volume-query", "§5.1.2", "swept-volume query time",
       "checking whether a point is inside a swept volume takes 4 us, about 2,000 times faster than the normal "
       "evaluation of C_z",
       run_query},
      {"swept-volume-offline", "§5.1.2", "building all swept volumes",
       "it took a bit less than 48 hours to generate the 276 approximations", run_offline},
  };
}

}  // namespace footlab::planners::discrete
