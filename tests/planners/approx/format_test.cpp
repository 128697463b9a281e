// The binary format: round trip, and one clear error for truncated, foreign or corrupted files.
#include <gtest/gtest.h>

#include "planners/approx/accuracy.hpp"
#include "planners/approx/format.hpp"
#include "planners/approx/test_functions.hpp"
#include "support/error.hpp"

using namespace footlab::planners::approx;
using footlab::InputError;

namespace {

CompiledApproximation sample_approximation(const Basis* basis = nullptr) {
  const TestFunction& t = test_function("cube-3d", "test");
  Parameters p;
  p.seed = 42;
  Approximator a(t.box, t.function, basis ? *basis : Basis::affine(3), p);
  a.run_until(1500);
  return compile(a, Provenance{"@cube-3d"});
}

std::string error_of(std::string_view bytes) {
  try {
    deserialise(bytes, "a.bin");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Format, RoundTripPreservesEverything) {
  for (bool quadratic : {false, true}) {
    Basis q = Basis::quadratic(3);
    const CompiledApproximation c = sample_approximation(quadratic ? &q : nullptr);
    const std::string bytes = serialise(c);
    const CompiledApproximation back = deserialise(bytes, "a.bin");
    EXPECT_EQ(serialise(back), bytes);
    EXPECT_EQ(back.data().provenance.seed, 42u);
    EXPECT_EQ(back.data().provenance.function, "@cube-3d");
    EXPECT_EQ(back.data().basis.exponents(), c.data().basis.exponents());
    const std::vector<double> pts = uniform_points(c.data().box, 5000, 3);
    for (std::size_t i = 0; i < 5000; ++i) ASSERT_EQ(back.evaluate(&pts[3 * i]), c.evaluate(&pts[3 * i]));
  }
}

TEST(Format, RejectsTruncatedFiles) {
  const std::string bytes = serialise(sample_approximation());
  for (std::size_t len : {std::size_t{0}, std::size_t{5}, std::size_t{8}, std::size_t{12}, std::size_t{20},
                          bytes.size() / 2, bytes.size() - 9, bytes.size() - 1}) {
    const std::string e = error_of(std::string_view(bytes).substr(0, len));
    EXPECT_NE(e, "") << len;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
    EXPECT_EQ(e.rfind("a.bin: ", 0), 0u) << e;
    if (len >= 8) {
      EXPECT_NE(e.find("truncated"), std::string::npos) << e;
    }
  }
  EXPECT_NE(error_of(bytes + "xx").find("unexpected data after the end"), std::string::npos);
}

TEST(Format, RejectsForeignFiles) {
  EXPECT_NE(error_of("{\"not\": \"an approximation\"}").find("not a footlab approximation file"), std::string::npos);
  EXPECT_NE(error_of(std::string(100, '\0')).find("bad magic"), std::string::npos);
}

TEST(Format, RejectsCorruptedFiles) {
  std::string bytes = serialise(sample_approximation());
  for (std::size_t at : {std::size_t{20}, bytes.size() / 3, bytes.size() / 2, bytes.size() - 3}) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x10);
    EXPECT_NE(error_of(bad).find("checksum mismatch"), std::string::npos) << at;
  }
}

TEST(Format, RejectsOtherVersions) {
  std::string bytes = serialise(sample_approximation());
  bytes[8] = 9;  // the version field follows the magic
  EXPECT_NE(error_of(bytes).find("version 9 is not supported"), std::string::npos);
}

TEST(Format, RejectsStructurallyBrokenTreesWithAValidChecksum) {
  ApproximationData d = sample_approximation().data();
  d.nodes[0].child = 0;  // a loop back to the root
  EXPECT_THROW(CompiledApproximation(d, "x"), InputError);
  d = sample_approximation().data();
  d.nodes.back().child = static_cast<std::int32_t>(d.leaf_count() + 5);
  EXPECT_THROW(CompiledApproximation(d, "x"), InputError);
}
