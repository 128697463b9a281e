// The wide (quadtree/octree-like) descent finds the same leaf as the binary tree.
#include <gtest/gtest.h>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/compiled.hpp"
#include "planners/approx/test_functions.hpp"

using namespace footlab::planners::approx;

TEST(Compiled, WideDescentMatchesBinaryTree) {
  for (const char* name : {"ball-2d", "swept-cube-3d", "components-4d", "ball-6d"}) {
    const TestFunction& t = test_function(name, "test");
    Parameters p;
    p.seed = 3;
    Approximator a(t.box, t.function, Basis::affine(t.box.dimension()), p);
    a.run_until(4000);
    const CompiledApproximation c = compile(a, Provenance{name});
    const std::size_t m = t.box.dimension();
    std::vector<double> pts = uniform_points(t.box, 20000, 9);
    pts.insert(pts.end(), a.sample_points().begin(), a.sample_points().end());  // points on split planes too
    for (std::size_t i = 0; i < pts.size() / m; ++i) {
      ASSERT_EQ(c.leaf_of(&pts[i * m]), c.binary_leaf(&pts[i * m])) << name << " point " << i;
      ASSERT_EQ(c.evaluate(&pts[i * m]), a.evaluate(&pts[i * m])) << name << " point " << i;
    }
  }
}

TEST(Compiled, SingleLeafTree) {
  const TestFunction& t = test_function("ball-2d", "test");
  Parameters p;
  Approximator a(t.box, [](const double*) { return 1.0; }, Basis::affine(2), p);
  a.run_until(100);
  const CompiledApproximation c = compile(a, Provenance{"one"});
  ASSERT_EQ(c.data().leaf_count(), 1u);
  const double x[4] = {0.3, -0.9, 0, 0};  // room for the inlined 4D descent
  EXPECT_EQ(c.evaluate(x), 1.0);
}
