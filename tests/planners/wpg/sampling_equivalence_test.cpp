// The batch sampling (constant pieces copied, one septic and one B per sample, the IK and the
// body frames only where their input changed) and f_sigma (self-collision bounds carried from
// sample to sample) against the frozen code of commit 068dd43 (bench/planners/wpg/baseline):
// the same samples and the same f_sigma, bit for bit (tolerance 0), on random transitions raw
// and smoothed, at rest and in the thesis's form, reachable or not, colliding or not.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <numbers>

#include "bench/planners/wpg/baseline/wpg_baseline.hpp"
#include "planners/wpg/feasibility.hpp"
#include "planners/wpg/random_walk.hpp"
#include "support/rng.hpp"

namespace footlab::planners::wpg {
namespace {

// The frozen code keeps the waist at its height: compared on the robot without the waist drop
// of long steps (with it, the poses differ by design).
const robot::Robot& R() {
  static const robot::Robot constant = constant_waist(robot::default_robot());
  return constant;
}

std::uint64_t bits(double x) { return std::bit_cast<std::uint64_t>(x); }

// Every field of two states, bit for bit; the first differing one is named.
::testing::AssertionResult same_state(const State& a, const State& b) {
  auto same = [](const auto& x, const auto& y) {
    for (int i = 0; i < x.size(); ++i)
      if (bits(x[i]) != bits(y[i])) return false;
    return true;
  };
  if (!same(a.com, b.com)) return ::testing::AssertionFailure() << "com";
  if (!same(a.com_velocity, b.com_velocity)) return ::testing::AssertionFailure() << "com_velocity";
  if (!same(a.com_acceleration, b.com_acceleration)) return ::testing::AssertionFailure() << "com_acceleration";
  if (!same(a.zmp, b.zmp)) return ::testing::AssertionFailure() << "zmp";
  if (bits(a.waist_yaw) != bits(b.waist_yaw)) return ::testing::AssertionFailure() << "waist_yaw";
  for (int f = 0; f < 2; ++f) {
    if (!same(a.foot[f], b.foot[f])) return ::testing::AssertionFailure() << "foot " << f;
    if (!same(a.foot_velocity[f], b.foot_velocity[f])) return ::testing::AssertionFailure() << "foot_velocity " << f;
  }
  return ::testing::AssertionSuccess();
}

::testing::AssertionResult same_samples(const std::vector<Sample>& a, const std::vector<Sample>& b) {
  if (a.size() != b.size()) return ::testing::AssertionFailure() << a.size() << " vs " << b.size() << " samples";
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (bits(a[i].t) != bits(b[i].t)) return ::testing::AssertionFailure() << "t of sample " << i;
    if (auto r = same_state(a[i].state, b[i].state); !r) return r << " of sample " << i << " (t = " << a[i].t << ")";
    if (a[i].reachable != b[i].reachable) return ::testing::AssertionFailure() << "reachable of sample " << i;
    for (int j = 0; j < robot::kJoints; ++j)
      if (bits(a[i].q[j]) != bits(b[i].q[j])) return ::testing::AssertionFailure() << "q" << j << " of sample " << i;
  }
  return ::testing::AssertionSuccess();
}

// Steps over the transition model's domain (§5.1.1, widened): some out of reach, some with
// the feet intersecting.
std::vector<Placement> domain_steps(support::Rng& rng, Side first_support, int transitions) {
  std::vector<Placement> steps;
  Side support = first_support;
  for (int i = 0; i < transitions; ++i) {
    const double sign = robot::lateral_sign(robot::other(support));
    steps.push_back({rng.uniform(-0.4, 0.4), sign * rng.uniform(0.0, 0.4), rng.uniform(-35, 35) * std::numbers::pi / 180});
    support = robot::other(support);
  }
  return steps;
}

struct Pair {
  Sequence ours;
  baseline::Sequence reference;
};
Pair make_pair(const std::vector<Placement>& steps, Side first, BoundarySolve solve, support::Rng* overlaps) {
  Pair p{make_walk(R(), first, steps, solve), baseline::make_walk(R(), first, steps, solve)};
  if (overlaps) {
    randomise_overlaps(*overlaps, p.ours);
    for (std::size_t k = 0; k < p.ours.overlaps().size(); ++k) p.reference.set_overlap(k, p.ours.overlaps()[k]);
  }
  return p;
}

TEST(SamplingEquivalence, SamplesAndFSigmaEqualTheFrozenCodeBitForBit) {
  support::Rng rng(2027);
  const robot::SelfCollision collision(R());
  const double dt = R().gait.sample_dt;
  int unreachable = 0, colliding = 0, reachable = 0, transitions = 0;
  for (int trial = 0; trial < 120; ++trial) {
    const Side first = trial % 2 ? Side::left : Side::right;
    const BoundarySolve solve = trial % 5 == 4 ? BoundarySolve::closed_form : BoundarySolve::at_rest;
    const int n = 1 + trial % 3;
    const std::vector<Placement> steps = trial % 3 == 0 ? random_steps(rng, first, n) : domain_steps(rng, first, n);
    const Pair p = make_pair(steps, first, solve, trial % 4 == 3 ? &rng : nullptr);
    transitions += n;
    // Sequence::at at random times and at every breakpoint.
    for (int i = 0; i < 50; ++i) {
      const double t = rng.uniform(0, p.ours.duration());
      ASSERT_TRUE(same_state(p.ours.at(t), p.reference.at(t))) << "trial " << trial << ", t = " << t;
    }
    for (double t : p.ours.breakpoints()) ASSERT_TRUE(same_state(p.ours.at(t), p.reference.at(t))) << "t = " << t;
    // The whole trajectory, and a window of it as smoothing samples it.
    const std::vector<Sample> ours = sample(R(), p.ours, dt), reference = baseline::sample(R(), p.reference, dt);
    ASSERT_TRUE(same_samples(ours, reference)) << "trial " << trial;
    const double t0 = rng.uniform(0, p.ours.duration() / 2), t1 = rng.uniform(t0, p.ours.duration());
    ASSERT_TRUE(same_samples(sample(R(), p.ours, dt, t0, t1), baseline::sample(R(), p.reference, dt, t0, t1)));
    // f_sigma and its terms.
    const Feasibility f = evaluate_feasibility(R(), collision, ours), g = baseline::evaluate_feasibility(R(), collision, reference);
    EXPECT_EQ(f.reachable, g.reachable);
    EXPECT_EQ(bits(f.min_self_distance), bits(g.min_self_distance)) << "trial " << trial;
    EXPECT_EQ(bits(f.min_joint_margin), bits(g.min_joint_margin));
    EXPECT_EQ(bits(f.max_zmp_deviation), bits(g.max_zmp_deviation));
    EXPECT_EQ(bits(f.mean_square_deviation), bits(g.mean_square_deviation));
    EXPECT_EQ(bits(f.f_sigma), bits(g.f_sigma));
    if (!f.reachable) ++unreachable;
    else if (f.min_self_distance <= 0) ++colliding;
    else ++reachable;
  }
  EXPECT_GT(transitions, 200);
  // The comparison saw every case.
  EXPECT_GT(unreachable, 0);
  EXPECT_GT(colliding, 0);
  EXPECT_GT(reachable, 10);
}

TEST(SamplingEquivalence, BodyFramesAndSweepEqualThePerSampleOnes) {
  support::Rng rng(11);
  const robot::SelfCollision collision(R());
  for (int trial = 0; trial < 20; ++trial) {
    const std::vector<Sample> s = sample(R(), make_walk(R(), Side::left, domain_steps(rng, Side::left, 2)), R().gait.sample_dt);
    const std::vector<robot::BodyFrames> frames = body_frames(R(), s);
    robot::SelfCollision::Sweep sweep(collision);
    double swept = 1e9, per_sample = 1e9, every_pair = 1e9;
    for (std::size_t i = 0; i < s.size(); ++i) {
      const robot::BodyFrames f = robot::body_frames(R(), waist_pose(R(), s[i].state), s[i].q);
      for (int k = 0; k < robot::kLinks; ++k) {
        ASSERT_TRUE(frames[i].link[k].R == f.link[k].R && frames[i].link[k].p == f.link[k].p) << "sample " << i;
      }
      swept = sweep.min_distance(frames[i], swept);
      per_sample = collision.min_distance(f, per_sample);
      ASSERT_EQ(bits(swept), bits(per_sample)) << "sample " << i;
      for (const auto& [a, b] : collision.pairs()) every_pair = std::min(every_pair, collision.pair_distance(f, a, b));
      ASSERT_EQ(bits(swept), bits(every_pair)) << "sample " << i;
    }
  }
}

}  // namespace
}  // namespace footlab::planners::wpg
