// The invariants the convergence proof of Thm. 3.3.1 relies on, and the sign-correctness of
// every local fit.
#include <map>

#include <gtest/gtest.h>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/approximator.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/local_fit.hpp"
#include "planners/approx/test_functions.hpp"
#include "support/error.hpp"

using namespace footlab::planners::approx;

namespace {

Approximator make(const std::string& name, SamplingVariant variant, std::uint64_t seed, Basis* basis = nullptr) {
  const TestFunction& t = test_function(name, "test");
  Parameters p;
  p.variant = variant;
  p.seed = seed;
  return Approximator(t.box, t.function, basis ? *basis : Basis::affine(t.box.dimension()), p);
}

const SamplingVariant kVariants[] = {SamplingVariant::uniform, SamplingVariant::farthest, SamplingVariant::spill};

}  // namespace

TEST(Approximator, LemmaLowerBoundOnCoHoldsAtEveryStep) {
  for (SamplingVariant v : kVariants)
    for (const char* name : {"ball-2d", "cube-3d"}) {
      Approximator a = make(name, v, 11);
      std::size_t checked = 0;
      a.set_observer([&](const Approximator& s) {
        for (int leaf : s.leaves()) {
          const Node& n = s.nodes()[leaf];
          const double k = static_cast<double>(n.samples.size());
          // Lemma 3.3.1: co(B) >= (k + 1) / (4 volume(B)).
          ASSERT_GE(s.co(leaf), (k + 1) / (4 * n.box.volume()) * (1 - 1e-12)) << name << " leaf " << leaf;
          ++checked;
        }
      });
      a.run_until(3000);
      EXPECT_GT(checked, 1000u);
    }
}

TEST(Approximator, EveryLeafIsPickedAgainInALongRun) {
  Approximator a = make("ball-2d", SamplingVariant::uniform, 5);
  a.run_until(500);
  const std::uint64_t snapshot = a.iterations();
  const std::vector<int> leaves = a.leaves();
  ASSERT_GT(leaves.size(), 10u);
  a.run_until(60000);
  for (int leaf : leaves) {
    // A leaf that was split was picked (only picked leaves receive samples in this variant).
    const Node& n = a.nodes()[leaf];
    EXPECT_GT(n.last_pick, snapshot) << "leaf " << leaf << " never picked again (picks " << n.picks << ")";
  }
}

TEST(Approximator, OneSignBoxesGetConstantLeavesOfThatSign) {
  for (SamplingVariant v : kVariants) {
    Approximator a = make("annulus-2d", v, 3);
    a.run_until(4000);
    std::size_t one_sign = 0;
    for (int leaf : a.leaves()) {
      const Node& n = a.nodes()[leaf];
      if (n.samples.empty()) continue;
      bool pos = false, neg = false;
      double lo = 1e300, hi = -1e300;
      for (auto s : n.samples) {
        (a.sample_value(s) > 0 ? pos : neg) = true;
        lo = std::min(lo, a.sample_value(s));
        hi = std::max(hi, a.sample_value(s));
      }
      if (pos && neg) {
        EXPECT_EQ(n.kind, LeafKind::frontier);
        continue;
      }
      ++one_sign;
      EXPECT_TRUE(n.function.is_constant(a.basis()));
      EXPECT_EQ(n.kind, pos ? LeafKind::positive : LeafKind::negative);
      // Lines 7 and 9 of Algorithm 1: min of C on positive samples, max on negative ones.
      EXPECT_EQ(n.function.coefficients[a.basis().constant_index()], pos ? lo : hi);
    }
    EXPECT_GT(one_sign, 20u);
  }
}

TEST(Approximator, EveryLocalFitHasTheRightSignOnItsSamples) {
  for (SamplingVariant v : kVariants)
    for (const char* name : {"annulus-2d", "swept-cube-3d", "components-4d"}) {
      Approximator a = make(name, v, 17);
      a.run_until(3000);
      std::size_t fitted = 0;
      for (int leaf : a.leaves()) {
        const Node& n = a.nodes()[leaf];
        std::vector<const double*> pts;
        std::vector<double> vals;
        for (auto s : n.samples) {
          pts.push_back(a.sample(s));
          vals.push_back(a.sample_value(s));
        }
        EXPECT_TRUE(signs_correct(a.basis(), n.function, pts, vals)) << name << " leaf " << leaf;
        fitted += n.function.is_constant(a.basis()) ? 0 : 1;
      }
      EXPECT_GT(fitted, 5u) << name;
      // The compiled evaluator gives every sample its sign too.
      const CompiledApproximation c = compile(a, Provenance{name});
      for (std::size_t s = 0; s < a.sample_count(); ++s)
        ASSERT_EQ(c.evaluate(a.sample(s)) > 0, a.sample_value(s) > 0) << name << " sample " << s;
    }
}

TEST(Approximator, QuadraticBasisFitsKeepTheSigns) {
  Basis q = Basis::quadratic(2);
  Approximator a = make("annulus-2d", SamplingVariant::uniform, 2, &q);
  a.run_until(3000);
  const CompiledApproximation c = compile(a, Provenance{"annulus"});
  for (std::size_t s = 0; s < a.sample_count(); ++s)
    ASSERT_EQ(c.evaluate(a.sample(s)) > 0, a.sample_value(s) > 0) << "sample " << s;
}

TEST(Approximator, SameSeedSameApproximation) {
  for (SamplingVariant v : kVariants) {
    Approximator a = make("cube-3d", v, 99), b = make("cube-3d", v, 99), c = make("cube-3d", v, 100);
    a.run_until(2000);
    b.run_until(2000);
    c.run_until(2000);
    EXPECT_EQ(a.sample_points(), b.sample_points());
    EXPECT_EQ(a.nodes().size(), b.nodes().size());
    EXPECT_NE(a.sample_points(), c.sample_points());
  }
}

TEST(Approximator, ErrorShrinksWithSamples) {
  const TestFunction& t = test_function("ball-2d", "test");
  const std::vector<double> pts = uniform_points(t.box, 20000, 1);
  Approximator a = make("ball-2d", SamplingVariant::uniform, 4);
  std::vector<double> errors;
  for (std::size_t budget : {200, 2000, 20000}) {
    a.run_until(budget);
    const CompiledApproximation c = compile(a, Provenance{"ball"});
    SignAccuracy acc;
    for (std::size_t i = 0; i < 20000; ++i) acc.add(t.function(&pts[2 * i]), c.evaluate(&pts[2 * i]));
    errors.push_back(acc.misclassified());
  }
  EXPECT_LT(errors[1], errors[0]);
  EXPECT_LT(errors[2], errors[1]);
  EXPECT_LT(errors[2], 0.005);
}

TEST(Approximator, SplitsAreCyclicAndHalve) {
  Approximator a = make("components-4d", SamplingVariant::uniform, 8);
  a.run_until(2000);
  for (const Node& n : a.nodes()) {
    if (n.is_leaf()) continue;
    const std::size_t dim = static_cast<std::size_t>(n.depth) % 4;  // §3.3.3
    const Node& l = a.nodes()[n.left];
    const Node& r = a.nodes()[n.right];
    EXPECT_EQ(l.box.hi[dim], n.box.centre(dim));
    EXPECT_EQ(r.box.lo[dim], n.box.centre(dim));
    EXPECT_DOUBLE_EQ(l.box.volume() + r.box.volume(), n.box.volume());
  }
}

TEST(Approximator, RejectsBadParameters) {
  Parameters p;
  p.max_samples_per_fit = p.samples_per_visit;
  EXPECT_THROW(validate(p, "p"), footlab::InputError);
  p = Parameters{};
  p.frontier_probability = 1.0;
  EXPECT_THROW(validate(p, "p"), footlab::InputError);
}
