// C = min_k c_k learnt component by component (Approximator::set_component_function): the
// samples' signs, exact kinks for affine components, the file of version 2 and its round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/approximator.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/format.hpp"
#include "support/binary.hpp"
#include "support/error.hpp"

using namespace footlab::planners::approx;

namespace {

// Two affine components whose minimum has a kink along x = y + 0.3 that crosses the zero level.
void two_planes(const double* x, double* out) {
  out[0] = x[0] - 0.1;
  out[1] = 0.4 - x[1] - 0.5 * x[0];
}

Approximator component_approximator(std::size_t samples, std::uint64_t seed = 5, bool fit_one_signed = false) {
  Parameters p;
  p.seed = seed;
  p.fit_one_signed = fit_one_signed;
  Approximator a(Box{{-1, -1}, {1, 1}}, [](const double*) { return 0.0; }, Basis::affine(2), p);
  a.set_component_function(2, [](const double* xs, std::size_t count, double* out) {
    for (std::size_t s = 0; s < count; ++s) two_planes(xs + 2 * s, out + 2 * s);
  });
  a.run_until(samples);
  a.fit_one_signed_leaves();
  return a;
}

double truth(const double* x) {
  double c[2];
  two_planes(x, c);
  return std::min(c[0], c[1]);
}

}  // namespace

TEST(Components, EveryLeafHasTheSignOfTheMinimumOnItsSamples) {
  const Approximator a = component_approximator(3000);
  const CompiledApproximation c = compile(a, Provenance{"min of two planes"});
  EXPECT_EQ(c.data().components, 2u);
  ASSERT_EQ(a.sample_components().size(), 2 * a.sample_count());
  for (std::size_t i = 0; i < a.sample_count(); ++i) {
    const double* x = a.sample(i);
    EXPECT_EQ(a.sample_value(i), std::min(a.sample_components()[2 * i], a.sample_components()[2 * i + 1]));
    EXPECT_EQ(a.sample_value(i), truth(x));
    ASSERT_EQ(c.evaluate(x) > 0, a.sample_value(i) > 0) << i;
    ASSERT_EQ(c.evaluate(x), a.evaluate(x)) << i;  // the tree's arithmetic is the compiled one
  }
}

TEST(Components, AffineComponentsAreFittedExactlySoTheKinkIsExact) {
  const Approximator a = component_approximator(3000);
  // In a fitted (mixed) leaf the least-squares fit of an affine component is the component
  // itself when it meets the constraints (every sample at least eps from zero), so the leaf is
  // min(c_0, c_1) on the whole leaf, kink included; one affine fit of the minimum cannot be (it
  // is concave, not affine).
  std::size_t fitted = 0, kinked = 0, exact = 0, kinked_exact = 0;
  const std::vector<double> pts = uniform_points(a.box(), 20000, 9);
  for (std::size_t i = 0; i < 20000; ++i) {
    const double* x = &pts[2 * i];
    const Node& n = a.nodes()[a.locate(x)];
    if (n.kind != LeafKind::frontier || n.samples.empty()) continue;
    ++fitted;
    double c[2];
    two_planes(x, c);
    const bool kink = (c[0] < c[1]) != (n.box.centre(0) - 0.1 < 0.4 - n.box.centre(1) - 0.5 * n.box.centre(0));
    const bool same = std::abs(a.evaluate(x) - truth(x)) < 1e-6;
    kinked += kink, exact += same, kinked_exact += kink && same;
  }
  EXPECT_GT(fitted, 100u);
  EXPECT_GT(kinked, 0u);  // some fitted leaves hold the kink
  EXPECT_GT(exact, fitted * 9 / 10);
  EXPECT_GT(kinked_exact, kinked * 9 / 10);
  // One affine fit of the minimum (T = 1, the same samples' function) misses it in such leaves.
  Parameters p;
  p.seed = 5;
  Approximator single(a.box(), truth, Basis::affine(2), p);
  single.run_until(3000);
  double worst = 0;
  for (std::size_t i = 0; i < 20000; ++i) {
    const double* x = &pts[2 * i];
    const Node& n = single.nodes()[single.locate(x)];
    if (n.kind != LeafKind::frontier || n.samples.empty()) continue;
    double c[2];
    two_planes(x, c);
    if ((c[0] < c[1]) != (n.box.centre(0) - 0.1 < 0.4 - n.box.centre(1) - 0.5 * n.box.centre(0)))
      worst = std::max(worst, std::abs(single.evaluate(x) - truth(x)));
  }
  EXPECT_GT(worst, 1e-3);
}

TEST(Components, OneSignedLeavesFollowTheirComponentsAndAskForTheSameSamples) {
  const Approximator constant = component_approximator(3000);
  const Approximator fitted = component_approximator(3000, 5, true);
  // The leaf sets, co(B) and the splits depend on the samples' signs only: the same samples, the
  // same tree, the same kinds.
  ASSERT_EQ(fitted.sample_points(), constant.sample_points());
  ASSERT_EQ(fitted.nodes().size(), constant.nodes().size());
  for (std::size_t i = 0; i < fitted.nodes().size(); ++i) ASSERT_EQ(fitted.nodes()[i].kind, constant.nodes()[i].kind);
  // Every leaf keeps the sign of C on its samples, in the tree and compiled.
  const CompiledApproximation c = compile(fitted, Provenance{"min of two planes"});
  for (std::size_t i = 0; i < fitted.sample_count(); ++i) {
    ASSERT_EQ(fitted.evaluate(fitted.sample(i)) > 0, fitted.sample_value(i) > 0) << i;
    ASSERT_EQ(c.evaluate(fitted.sample(i)), fitted.evaluate(fitted.sample(i))) << i;
  }
  // In a one-signed leaf the fits of affine components are the components, so the leaf is C
  // itself, zero level included where it crosses the leaf between the samples; the constant of
  // §3.3.4 is exact nowhere there.
  std::size_t one_signed = 0, exact = 0, exact_before = 0, wrong = 0, wrong_before = 0;
  const std::vector<double> pts = uniform_points(fitted.box(), 20000, 9);
  for (std::size_t i = 0; i < 20000; ++i) {
    const double* x = &pts[2 * i];
    const Node& n = fitted.nodes()[fitted.locate(x)];
    if (n.kind == LeafKind::frontier) continue;
    ++one_signed;
    exact += std::abs(fitted.evaluate(x) - truth(x)) < 1e-6;
    exact_before += std::abs(constant.evaluate(x) - truth(x)) < 1e-6;
    wrong += (fitted.evaluate(x) > 0) != (truth(x) > 0);
    wrong_before += (constant.evaluate(x) > 0) != (truth(x) > 0);
  }
  EXPECT_GT(one_signed, 10000u);
  EXPECT_GT(exact, one_signed * 9 / 10);
  EXPECT_LT(exact_before, one_signed / 100);
  EXPECT_LE(wrong, wrong_before);
  // Without components the option changes nothing (the thesis's constants).
  Parameters p;
  p.seed = 5;
  p.fit_one_signed = true;
  Approximator single(Box{{-1, -1}, {1, 1}}, truth, Basis::affine(2), p);
  single.run_until(1000);
  single.fit_one_signed_leaves();
  for (int leaf : single.leaves()) {
    if (single.nodes()[leaf].kind != LeafKind::frontier) {
      ASSERT_TRUE(single.nodes()[leaf].function.is_constant(single.basis()));
    }
  }
}

// Three components (the third never the minimum where it matters: 0.9 - 0.1 x_0 > 0 on B0), so
// that dropping the blocks positive on a leaf has something to drop.
void three_parts(const double* x, double* out) {
  two_planes(x, out);
  out[2] = 0.9 - 0.1 * x[0];
}

Approximator three_part_approximator(const Basis& basis, bool drop) {
  Parameters p;
  p.seed = 11;
  p.fit_one_signed = true;
  p.drop_positive_blocks = drop;
  Approximator a(Box{{-1, -1}, {1, 1}}, [](const double*) { return 0.0; }, basis, p);
  a.set_component_function(3, [](const double* xs, std::size_t count, double* out) {
    for (std::size_t s = 0; s < count; ++s) three_parts(xs + 2 * s, out + 3 * s);
  });
  a.run_until(3000);
  a.fit_one_signed_leaves();
  return a;
}

TEST(Components, DroppingThePositiveBlocksKeepsEverySignAndWritesVersionThree) {
  for (const Basis& basis : {Basis::affine(2), Basis::quadratic(2)}) {
    const Approximator all = three_part_approximator(basis, false);
    const Approximator dropped = three_part_approximator(basis, true);
    ASSERT_EQ(dropped.sample_points(), all.sample_points());  // the same samples and tree
    ASSERT_EQ(dropped.nodes().size(), all.nodes().size());
    std::size_t blocks = 0, leaves = 0;
    for (int leaf : dropped.leaves()) {
      blocks += dropped.nodes()[leaf].function.components(basis);
      ++leaves;
      ASSERT_EQ(all.nodes()[leaf].function.components(basis), 3u);
    }
    EXPECT_LT(blocks, 2 * leaves);  // the third component is dropped everywhere, often another
    EXPECT_GE(blocks, leaves);
    // The value changes (a minimum over fewer fits) but never its sign, and the compiled file
    // (version 3) is the tree bit for bit.
    const CompiledApproximation c = compile(dropped, Provenance{"three parts"});
    const std::string bytes = serialise(c);
    std::uint32_t version = 0;
    std::memcpy(&version, bytes.data() + 8, 4);
    EXPECT_EQ(version, kFormatVersionLeafBlocks);
    const CompiledApproximation back = deserialise(bytes, "d.bin");
    EXPECT_EQ(serialise(back), bytes);
    EXPECT_EQ(back.data().leaf_count(), dropped.leaves().size());
    const std::vector<double> pts = uniform_points(dropped.box(), 20000, 6);
    for (std::size_t i = 0; i < 20000; ++i) {
      const double* x = &pts[2 * i];
      ASSERT_EQ(dropped.evaluate(x) > 0, all.evaluate(x) > 0) << i;
      ASSERT_EQ(c.evaluate(x), dropped.evaluate(x)) << i;
      ASSERT_EQ(back.evaluate(x), c.evaluate(x)) << i;
    }
    for (std::size_t i = 0; i < dropped.sample_count(); ++i)
      ASSERT_EQ(c.evaluate(dropped.sample(i)) > 0, dropped.sample_value(i) > 0) << i;
    // Without drop_positive_blocks the file is of version 2, as before.
    const std::string full = serialise(compile(all, Provenance{"three parts"}));
    std::memcpy(&version, full.data() + 8, 4);
    EXPECT_EQ(version, kFormatVersionComponents);
    // A leaf of 0 blocks, or of more than T (resealed: only the field is wrong), is rejected.
    // The first leaf's count: before the leaves, the samples and the checksum (u64 count + f64s each).
    const ApproximationData& d = c.data();
    const std::size_t at = bytes.size() - 8 - (8 + 8 * d.sample_values.size()) - (8 + 8 * d.sample_points.size()) -
                           (8 + 8 * d.leaves.size()) - d.leaf_blocks.size();
    ASSERT_EQ(static_cast<std::uint8_t>(bytes[at]), d.leaf_blocks[0]);
    for (std::uint8_t wrong : {std::uint8_t{0}, std::uint8_t{4}}) {
      std::string patched = bytes;
      patched[at] = static_cast<char>(wrong);
      const std::uint64_t sum = footlab::support::fnv1a64(std::string_view(patched).substr(0, patched.size() - 8));
      std::memcpy(patched.data() + patched.size() - 8, &sum, 8);
      try {
        deserialise(patched, "d.bin");
        ADD_FAILURE() << "a leaf of " << int(wrong) << " blocks was read";
      } catch (const footlab::InputError& e) {
        EXPECT_NE(std::string(e.what()).find("blocks outside 1..T"), std::string::npos) << e.what();
      }
    }
  }
}

TEST(Components, TheFileIsVersionTwoAndReadsBack) {
  const CompiledApproximation c = compile(component_approximator(1500), Provenance{"min of two planes"});
  const std::string bytes = serialise(c);
  std::uint32_t version = 0;
  std::memcpy(&version, bytes.data() + 8, 4);
  EXPECT_EQ(version, kFormatVersionComponents);
  const CompiledApproximation back = deserialise(bytes, "c.bin");
  EXPECT_EQ(back.data().components, 2u);
  EXPECT_EQ(serialise(back), bytes);
  const std::vector<double> pts = uniform_points(c.data().box, 5000, 3);
  for (std::size_t i = 0; i < 5000; ++i) ASSERT_EQ(back.evaluate(&pts[2 * i]), c.evaluate(&pts[2 * i]));
  // A T = 1 approximation is written as version 1, as before.
  Approximator plain(Box{{-1, -1}, {1, 1}}, truth, Basis::affine(2), Parameters{});
  plain.run_until(200);
  const std::string v1 = serialise(compile(plain, Provenance{"plain"}));
  std::memcpy(&version, v1.data() + 8, 4);
  EXPECT_EQ(version, kFormatVersion);
  // A version-2 file claiming one component (resealed, so only the field is wrong): rejected, named.
  std::string patched = bytes;
  const std::size_t at = 8 + 4 + 8 + 4 + 2 * 2 * 8 + 4 + 3 * 2;  // after m, the box, K and its exponents
  std::uint32_t t = 0;
  std::memcpy(&t, patched.data() + at, 4);
  ASSERT_EQ(t, 2u);
  t = 1;
  std::memcpy(patched.data() + at, &t, 4);
  const std::uint64_t sum = footlab::support::fnv1a64(std::string_view(patched).substr(0, patched.size() - 8));
  std::memcpy(patched.data() + patched.size() - 8, &sum, 8);
  try {
    deserialise(patched, "c.bin");
    ADD_FAILURE() << "a file of one component in version 2 was read";
  } catch (const footlab::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("components 1 outside 2..64"), std::string::npos) << e.what();
  }
}

TEST(Components, TheCompiledQuadraticLeavesAreTheTreesBitForBit) {
  // The compiled evaluator's path for degree-2 bases against LeafFunction::evaluate, with one
  // component and with two.
  for (bool two : {false, true}) {
    Parameters p;
    p.seed = 3;
    Approximator a(Box{{-1, -1}, {1, 1}}, truth, Basis::quadratic(2), p);
    if (two)
      a.set_component_function(2, [](const double* xs, std::size_t count, double* out) {
        for (std::size_t s = 0; s < count; ++s) two_planes(xs + 2 * s, out + 2 * s);
      });
    a.run_until(2000);
    const CompiledApproximation c = compile(a, Provenance{"quadratic"});
    const std::vector<double> pts = uniform_points(a.box(), 5000, 4);
    std::size_t curved = 0;
    for (std::size_t i = 0; i < 5000; ++i) {
      ASSERT_EQ(c.evaluate(&pts[2 * i]), a.evaluate(&pts[2 * i])) << i;
      curved += !a.nodes()[a.locate(&pts[2 * i])].function.is_constant(a.basis());
    }
    for (std::size_t i = 0; i < a.sample_count(); ++i) {
      ASSERT_EQ(c.evaluate(a.sample(i)), a.evaluate(a.sample(i)));
      ASSERT_EQ(c.evaluate(a.sample(i)) > 0, a.sample_value(i) > 0);
    }
    EXPECT_GT(curved, 100u);
  }
}

TEST(Components, TheCompiledQuadraticLeavesInFourDimensionsAreTheTreesBitForBit) {
  // The fixed-size path of Basis::quadratic(4) (the step feasibility's), leaves of 1..3 blocks.
  Parameters p;
  p.seed = 2;
  p.fit_one_signed = true;
  p.drop_positive_blocks = true;
  const Box box{{-1, -1, -1, -1}, {1, 1, 1, 1}};
  Approximator a(box, [](const double*) { return 0.0; }, Basis::quadratic(4), p);
  a.set_component_function(3, [](const double* xs, std::size_t count, double* out) {
    for (std::size_t s = 0; s < count; ++s) {
      const double* x = xs + 4 * s;
      out[3 * s] = 0.5 - x[0] * x[0] - x[1] * x[1];
      out[3 * s + 1] = x[2] + 0.3 * x[3] + 0.2;
      out[3 * s + 2] = 2 - x[3];
    }
  });
  a.run_until(4000);
  a.fit_one_signed_leaves();
  const CompiledApproximation c = deserialise(serialise(compile(a, Provenance{"4d"})), "q.bin");
  EXPECT_FALSE(c.data().leaf_blocks.empty());
  // The query's records (header, then the leaf's fields) hold every leaf of variable length.
  const ApproximationData& d = c.data();
  std::size_t start = 0;
  for (std::size_t l = 0; l < d.leaf_count(); ++l) {
    const std::size_t r = c.record_start(l), length = 8 + d.blocks_of(l) * 15;
    ASSERT_EQ(c.record_leaf(r), static_cast<int>(l));
    ASSERT_EQ(c.record_blocks(r), d.blocks_of(l));
    ASSERT_EQ(std::memcmp(c.record_fields(r), &d.leaves[start], length * sizeof(double)), 0) << l;
    start += length;
  }
  ASSERT_EQ(start, d.leaves.size());
  const std::vector<double> pts = uniform_points(box, 20000, 8);
  for (std::size_t i = 0; i < 20000; ++i) ASSERT_EQ(c.evaluate(&pts[4 * i]), a.evaluate(&pts[4 * i])) << i;
  for (std::size_t i = 0; i < a.sample_count(); ++i) {
    ASSERT_EQ(c.evaluate(a.sample(i)), a.evaluate(a.sample(i)));
    ASSERT_EQ(c.evaluate(a.sample(i)) > 0, a.sample_value(i) > 0);
  }
}

TEST(Components, OnlyBeforeTheFirstIterationAndAtLeastTwo) {
  Approximator a(Box{{-1, -1}, {1, 1}}, truth, Basis::affine(2), Parameters{});
  EXPECT_THROW(a.set_component_function(1, [](const double*, std::size_t, double*) {}), footlab::InputError);
  a.run_until(10);
  EXPECT_ANY_THROW(a.set_component_function(2, [](const double*, std::size_t, double*) {}));
}
