#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <filesystem>

#include "planners/approx/format.hpp"
#include "planners/feasibility/build.hpp"
#include "planners/feasibility/parameter_space.hpp"
#include "planners/feasibility/region.hpp"
#include "planners/feasibility/steer.hpp"
#include "support/error.hpp"
#include "support/files.hpp"
#include "support/rng.hpp"

namespace footlab::planners::feasibility {
namespace {

namespace fs = std::filesystem;

const StepEvaluator& E() {
  static const StepEvaluator e(robot::default_robot());
  return e;
}

BuildOptions options(std::size_t samples, int jobs, fs::path journal = {}) {
  BuildOptions o;
  o.samples = samples;
  o.seed = 7;
  o.jobs = jobs;
  o.journal = std::move(journal);
  o.progress = false;
  return o;
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "footlab_feasibility_build_test";
  fs::create_directories(dir);
  return dir / name;
}

const BuildResult& small_build() {
  static const BuildResult b = build_approximation(E(), options(1500, 2));
  return b;
}

TEST(Build, TheSameApproximationWhateverTheThreadCount) {
  const BuildResult one = build_approximation(E(), options(200, 1)), two = build_approximation(E(), options(200, 2));
  EXPECT_EQ(approx::serialise(one.approximation), approx::serialise(two.approximation));
  EXPECT_EQ(one.stats.samples, 200u);
  EXPECT_EQ(one.stats.evaluated, 200u);
  // The values stored are the margins of f_sigma at the samples: its sign, in [-1, 1].
  const auto& pts = one.approximation.data().sample_points;
  const auto& vals = one.approximation.data().sample_values;
  std::size_t inside = 0;
  for (std::size_t k = 0; k < vals.size(); ++k) {
    const wpg::Feasibility f = E().evaluate(step_of(&pts[4 * k]));
    EXPECT_EQ(vals[k], target_value(BuildTarget::margin, f, E().margins()));
    EXPECT_EQ(vals[k] > 0, f.f_sigma > 0);
    EXPECT_LE(std::abs(vals[k]), 1.0);
    inside += std::abs(vals[k]) < 1;
  }
  EXPECT_GT(inside, vals.size() / 2);  // continuous, not a sign
}

TEST(Build, TheSignTargetIsTheThesisForm) {
  BuildOptions o = options(200, 2);
  o.target = BuildTarget::sign;
  const BuildResult b = build_approximation(E(), o);
  const auto& pts = b.approximation.data().sample_points;
  const auto& vals = b.approximation.data().sample_values;
  for (std::size_t k = 0; k < vals.size(); ++k) EXPECT_EQ(vals[k], sign_of(E().evaluate(step_of(&pts[4 * k])).f_sigma));
  EXPECT_NE(approx::serialise(b.approximation), approx::serialise(build_approximation(E(), options(200, 2)).approximation));
}

TEST(Build, TheMarginIsDimensionlessBoundedAndHasTheSignOfFSigma) {
  const wpg::Margins m;
  wpg::Feasibility f;
  auto margin = [&](double sc, double jl, double zd, double vz) {
    f.sc_term = sc, f.jl_term = jl, f.zd_term = zd, f.vz_term = vz;
    f.f_sigma = std::min({sc, jl, zd, vz});
    return target_value(BuildTarget::margin, f, m);
  };
  // The term nearest its limit in units of its own margin, not in its own unit.
  EXPECT_DOUBLE_EQ(margin(0.5 * m.sc, 1.0, m.zd, 0.9 * m.vz), 0.5);
  EXPECT_DOUBLE_EQ(margin(0.01, 1.0, -0.25 * m.zd, 0.0009), -0.25);
  EXPECT_EQ(margin(0.01, 1.0, -3 * m.zd, 0.0009), -1.0);  // clamped
  EXPECT_EQ(margin(0.0, 1.0, m.zd, m.vz), 0.0);            // f_sigma = 0: not positive
  f.reachable = false;
  f.f_sigma = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(target_value(BuildTarget::margin, f, m), -1.0);
  EXPECT_EQ(target_value(BuildTarget::sign, f, m), -1.0);
  EXPECT_EQ(parse_target("sign", "t"), BuildTarget::sign);
  EXPECT_THROW(parse_target("step", "t"), footlab::InputError);
}

TEST(Build, ResumesFromATornJournal) {
  const fs::path journal = scratch("resume.journal");
  fs::remove(journal);
  BuildOptions margin = options(300, 2, journal);
  margin.target = BuildTarget::margin;  // one value a record
  const BuildResult whole = build_approximation(E(), margin);
  EXPECT_EQ(whole.stats.evaluated, 300u);
  // A kill mid-write: half the records and a torn one.
  const std::uintmax_t size = fs::file_size(journal), record = 5 * sizeof(double);
  const std::uintmax_t header = size - 300 * record;
  fs::resize_file(journal, header + 140 * record + 13);
  margin.jobs = 1;
  const BuildResult resumed = build_approximation(E(), margin);
  EXPECT_EQ(resumed.stats.replayed, 140u);
  EXPECT_EQ(resumed.stats.evaluated, 160u);
  EXPECT_EQ(approx::serialise(resumed.approximation), approx::serialise(whole.approximation));
  EXPECT_EQ(fs::file_size(journal), size);
  // Another seed, or the other target, does not reuse it.
  BuildOptions other = margin;
  other.seed = 8;
  EXPECT_THROW(build_approximation(E(), other), footlab::InputError);
  other = margin;
  other.target = BuildTarget::sign;
  EXPECT_THROW(build_approximation(E(), other), footlab::InputError);
}

TEST(Build, TheTermsTargetLearnsTheMarginTermByTerm) {
  BuildOptions o = options(300, 1);
  o.target = BuildTarget::terms;
  const BuildResult one = build_approximation(E(), o);
  o.jobs = 2;
  const BuildResult two = build_approximation(E(), o);
  const std::string bytes = approx::serialise(one.approximation);
  EXPECT_EQ(bytes, approx::serialise(two.approximation));  // whatever the thread count
  const approx::CompiledApproximation& c = one.approximation;
  EXPECT_EQ(c.data().components, kTermCount);
  const approx::CompiledApproximation back = approx::deserialise(bytes, "FEAS.bin");
  const auto& pts = c.data().sample_points;
  const auto& vals = c.data().sample_values;
  std::size_t mixed = 0;
  for (std::size_t k = 0; k < vals.size(); ++k) {
    const wpg::Feasibility f = E().evaluate(step_of(&pts[4 * k]));
    // The value is the margin's C, min of the clamped components, with f_sigma's sign ...
    EXPECT_EQ(vals[k], target_value(BuildTarget::margin, f, E().margins()));
    EXPECT_EQ(vals[k], target_value(BuildTarget::terms, f, E().margins()));
    double parts[kTermCount];
    target_components(f, E().margins(), parts);
    for (double p : parts) EXPECT_TRUE(p >= -1 && p <= 1);
    mixed += (parts[0] > 0) != (parts[2] > 0);
    // ... and the approximation has it on every sample, read back from the file as well.
    EXPECT_EQ(c.evaluate(&pts[4 * k]) > 0, f.f_sigma > 0);
    EXPECT_EQ(back.evaluate(&pts[4 * k]), c.evaluate(&pts[4 * k]));
  }
  EXPECT_GT(mixed, 0u);  // the terms do not agree: the components carry more than C
  EXPECT_EQ(parse_target("terms", "t"), BuildTarget::terms);
}

TEST(Build, TheTermsTargetResumesFromATornJournal) {
  const fs::path journal = scratch("resume-terms.journal");
  fs::remove(journal);
  BuildOptions o = options(300, 2, journal);
  o.target = BuildTarget::terms;
  const BuildResult whole = build_approximation(E(), o);
  // Records of the point and its four components.
  const std::uintmax_t size = fs::file_size(journal), record = (4 + kTermCount) * sizeof(double);
  const std::uintmax_t header = size - 300 * record;
  fs::resize_file(journal, header + 100 * record + 21);
  o.jobs = 1;
  const BuildResult resumed = build_approximation(E(), o);
  EXPECT_EQ(resumed.stats.replayed, 100u);
  EXPECT_EQ(resumed.stats.evaluated, 200u);
  EXPECT_EQ(approx::serialise(resumed.approximation), approx::serialise(whole.approximation));
  EXPECT_EQ(fs::file_size(journal), size);
  o.target = BuildTarget::margin;  // the margin's journal holds one value a record: not this one
  EXPECT_THROW(build_approximation(E(), o), footlab::InputError);
  o.target = BuildTarget::terms;
  o.basis = o.basis == "affine" ? "quadratic" : "affine";  // the basis changes the points asked for
  EXPECT_THROW(build_approximation(E(), o), footlab::InputError);
}

TEST(Build, OneSignedLeavesAreFittedWithTheSameSamplesAsTheConstants) {
  // The default fits the four terms in the one-signed leaves too; the samples asked for are those
  // of the constants of §3.3.4, so one's journal replays entirely into the other.
  const fs::path journal = scratch("one-signed.journal");
  fs::remove(journal);
  BuildOptions o = options(3000, 2, journal);  // few one-signed leaves before a few thousand
  EXPECT_TRUE(o.fit_one_signed);
  o.fit_one_signed = false;
  const BuildResult constant = build_approximation(E(), o);
  o.fit_one_signed = true;
  const BuildResult fitted = build_approximation(E(), o);
  EXPECT_EQ(fitted.stats.replayed, 3000u);
  EXPECT_EQ(fitted.stats.evaluated, 0u);
  const approx::ApproximationData& a = fitted.approximation.data();
  const approx::ApproximationData& b = constant.approximation.data();
  EXPECT_EQ(a.sample_points, b.sample_points);
  EXPECT_EQ(a.leaf_count(), b.leaf_count());
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.sample_count(); ++k) {
    const double* x = &a.sample_points[4 * k];
    EXPECT_EQ(fitted.approximation.evaluate(x) > 0, a.sample_values[k] > 0);  // the sign of every sample
    differ += fitted.approximation.evaluate(x) != constant.approximation.evaluate(x);
  }
  EXPECT_GT(differ, 0u);  // the one-signed leaves hold fits, not the constants
}

TEST(Region, SymmetricConvexAndPositiveOnRandomPairs) {
  const approx::CompiledApproximation& f = small_build().approximation;
  const RegionResult r = find_region(f);
  ASSERT_TRUE(r.found);
  const Region& R = r.region;
  EXPECT_GT(R.area(), 0);
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& v : R.vertices) centroid += v / static_cast<double>(R.vertices.size());
  for (const auto& v : R.vertices) {
    EXPECT_TRUE(R.contains(v + 1e-9 * (centroid - v)));
    const Eigen::Vector2d mirror(-v.x(), v.y());
    EXPECT_TRUE(R.contains(mirror + 1e-9 * (centroid - mirror)));  // symmetric about the y-axis
    EXPECT_FALSE(R.contains(v - 1e-9 * (centroid - v)));
  }
  support::Rng rng(3);
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector2d a = R.uniform_point(rng), b = R.uniform_point(rng);
    ASSERT_TRUE(R.contains(a) && R.contains(b));
    const double x[4] = {a.x(), a.y(), b.x(), b.y()};
    ASSERT_GT(f.evaluate(x), 0) << a.transpose() << " -> " << b.transpose();
  }
}

TEST(Region, RepeatedOrHugeVerticesAreBadInput) {
  const fs::path dir = fs::temp_directory_path() / ("footlab-region-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  auto read = [&](const std::string& vertices) {
    footlab::support::write_file_atomic(dir / "REGION.json", "{\"vertices\": " + vertices + "}");
    return read_region((dir / "REGION.json").string());
  };
  EXPECT_EQ(read("[[-0.05, 0.18], [0.05, 0.18], [0.08, 0.29], [-0.08, 0.29]]").vertices.size(), 4u);
  EXPECT_THROW(read("[[-0.05, 0.18], [0.05, 0.18], [0.05, 0.18], [0.08, 0.29], [-0.08, 0.29]]"), footlab::InputError);
  EXPECT_THROW(read("[[-1e308, 0.18], [1e308, 0.18], [1e308, 1e308], [-1e308, 1e308]]"), footlab::InputError);
  fs::remove_all(dir);
}

TEST(Steer, TheThesisMechanismExecutesTheLastRequestJudgedFeasibleAtEachBoundary) {
  const approx::CompiledApproximation& f = small_build().approximation;
  Stream s = scripted_stream(16, 5);
  SteerOptions o;
  o.mechanism = Mechanism::thesis;
  o.jobs = 2;
  const SteerResult r = steer(f, E(), s, o);
  o.jobs = 1;
  EXPECT_EQ(steer(f, E(), s, o).to_json(), r.to_json());  // the same whatever the thread count
  EXPECT_EQ(r.requests, s.requests.size());
  EXPECT_EQ(r.steps.size() + r.idle_periods, s.requests.size() / 40);
  // Replay of Fig. 3.9 from the executed steps: at each boundary, the last request of the
  // period with a positive approximation from the posture the step starts from.
  std::size_t k = 0;
  for (std::size_t period = 0; period < s.requests.size() / 40 && k < r.steps.size(); ++period) {
    const ExecutedStep& e = r.steps[k];
    if (std::abs(e.t - 0.8 * static_cast<double>(period + 1)) > 1e-9) continue;
    std::optional<std::size_t> last;
    for (std::size_t i = 40 * period; i < 40 * (period + 1); ++i) {
      const double x[4] = {e.step.from.x, e.step.from.y, s.requests[i].x, s.requests[i].y};
      if (parameter_box().contains(x) && f.evaluate(x) > 0) last = i;
    }
    ASSERT_TRUE(last);
    EXPECT_EQ(e.step.to.x, s.requests[*last].x);
    EXPECT_EQ(e.step.to.y, s.requests[*last].y);
    EXPECT_EQ(e.truth.f_sigma, E().evaluate(e.step).f_sigma);
    ++k;
  }
  EXPECT_EQ(k, r.steps.size());
}

}  // namespace
}  // namespace footlab::planners::feasibility

namespace footlab::planners::feasibility {
namespace {

TEST(Steer, TheVerifiedMechanismExecutesOnlyStepsFeasibleByFSigma) {
  const approx::CompiledApproximation& f = small_build().approximation;
  const Stream s = scripted_stream(16, 5);
  const SteerResult r = steer(f, E(), s, SteerOptions{});
  EXPECT_GE(r.steps.size(), 3u);
  EXPECT_EQ(r.steps.size() + r.idle_periods, s.requests.size() / 40);
  EXPECT_EQ(r.idle_periods, r.idle_no_candidate + r.verification.all_rejected);
  EXPECT_LE(r.verification.max_evaluations, r.verification.budget);
  for (const ExecutedStep& e : r.steps) {
    EXPECT_GT(E().evaluate(e.step).f_sigma, 0);
    // Each executed request was judged feasible from the posture it starts from.
    const Request& q = s.requests[e.request_index];
    const double x[4] = {e.step.from.x, e.step.from.y, q.x, q.y};
    EXPECT_GT(f.evaluate(x), 0);
    EXPECT_EQ(e.request_index / 40 + 1, static_cast<std::size_t>(std::lround(e.t / 0.8)));
  }
}

}  // namespace
}  // namespace footlab::planners::feasibility
