// Angle bounds (4.46)-(4.49) and Theorem 4.3.1 at hand-computed points, their assumptions,
// monotonicity and limits.
#include <cmath>

#include <gtest/gtest.h>

#include "bounds/leg_bound.hpp"
#include "support/error.hpp"

namespace footlab::bounds {
namespace {

// Standard values (§4.3.5): l = 0.3, lambda_min = lambda_max = pi/3, gamma_max = pi/4,
// r_T = r_C = 0.15, r_F = 0.2. At ||dL|| = 0.15, |dtheta| = 0.2, by hand:
//   2 l sin(lambda_min/2) = 0.6 * 1/2 = 0.3, so alpha_max = asin(0.15/0.3) = asin(1/2) = pi/6;
//   (4.46) 2 sin(pi/12) = (sqrt 6 - sqrt 2)/2 = 0.5176380902;
//   (E.8) argument sqrt 2 * (sqrt 6 - sqrt 2)/2 = sqrt 3 - 1;
//   (4.47) 2 sin(asin(sqrt 3 - 1)/2) = sqrt(2 - 2 sqrt(1 - (sqrt 3 - 1)^2)) = sqrt(2 - 2 sqrt(2 sqrt 3 - 3)) = 0.7984359227;
//   (F.5) beta_max = pi/6 - asin(1/2 - 0.15/0.6) = pi/6 - asin(1/4) = 0.2709185205, (4.48) 2 sin(beta_max/2) = 0.2700907567;
//   (4.49) cos g/(4 cos g - 2) = (2 + sqrt 2)/4, so 2 sin(0.2 (2 + sqrt 2)/4) = 0.3397654796.
constexpr double kAlpha1 = 0.5176380902050417;
constexpr double kAlpha2 = 0.7984359227474513;
constexpr double kBeta = 0.2700907567377265;
constexpr double kDelta = 0.33976547962410814;

TEST(AngleBounds, HandComputedPoint) {
  const AngleBounds a = angle_bounds(Parameters{}, 0.15, 0.2);
  ASSERT_TRUE(a.valid);
  EXPECT_NEAR(a.alpha_max(), kPi / 6, 1e-14);
  EXPECT_NEAR(a.alpha1, (std::sqrt(6.0) - std::sqrt(2.0)) / 2, 1e-14);
  EXPECT_NEAR(a.alpha2, std::sqrt(2 - 2 * std::sqrt(2 * std::sqrt(3.0) - 3)), 1e-14);
  EXPECT_NEAR(a.alpha2, kAlpha2, 1e-14);
  EXPECT_NEAR(a.beta_max(kPi / 3), kPi / 6 - std::asin(0.25), 1e-14);
  EXPECT_NEAR(a.beta, kBeta, 1e-14);
  EXPECT_NEAR(a.delta_theta, 2 * std::sin(0.2 * (2 + std::sqrt(2.0)) / 4), 1e-14);
  EXPECT_NEAR(a.delta_theta, kDelta, 1e-14);
}

TEST(AngleBounds, ChordFormulasAgreeWithTheTrigonometricOnes) {
  Parameters p;
  p.lambda_max = 0.9 * kPi;
  for (double dL : {1e-9, 1e-6, 1e-3, 0.01, 0.1, 0.19}) {
    const AngleBounds a = angle_bounds(p, dL, 0.1);
    ASSERT_TRUE(a.valid) << dL;
    const double alpha_max = std::asin(dL / (2 * p.l * std::sin(p.lambda_min / 2)));
    EXPECT_NEAR(a.alpha1, 2 * std::sin(alpha_max / 2), 1e-13 * std::max(1.0, a.alpha1));
    EXPECT_NEAR(a.alpha2, 2 * std::sin(std::asin(2 * std::sin(alpha_max / 2) / std::cos(p.gamma_max)) / 2), 1e-13);
    const double beta_max = p.lambda_max / 2 - std::asin(std::sin(p.lambda_max / 2) - dL / (2 * p.l));
    EXPECT_NEAR(a.beta, 2 * std::sin(beta_max / 2), 1e-12 * std::max(1e-3, a.beta));
  }
}

TEST(AngleBounds, EachAssumptionFires) {
  const Parameters p;
  // (E.7): ||dL|| > 2 l sin(lambda_min/2) = 0.3.
  EXPECT_TRUE(angle_bounds(p, 0.31, 0).fails(Assumption::alpha_arcsin_domain));
  EXPECT_EQ(angle_bounds(p, 0.31, 0).failed, Assumption::alpha_arcsin_domain);
  // (E.8): 2 sin(alpha_max/2) > cos(pi/4) once sin(alpha_max) > 0.6614, i.e. ||dL|| > 0.198; at 0.25 (E.7) holds.
  const AngleBounds e8 = angle_bounds(p, 0.25, 0);
  EXPECT_FALSE(e8.valid);
  EXPECT_EQ(e8.failed, Assumption::alpha2_arcsin_domain);
  EXPECT_FALSE(e8.fails(Assumption::alpha_arcsin_domain));
  EXPECT_TRUE(angle_bounds(p, 0.19, 0).valid);
  // (F.5): sin(lambda_max/2) - ||dL||/(2l) < -1 needs ||dL|| > 0.6 (1 + 1/2) = 0.9 (E.7 fails first).
  EXPECT_TRUE(angle_bounds(p, 0.91, 0).fails(Assumption::beta_arcsin_domain));
  EXPECT_FALSE(angle_bounds(p, 0.89, 0).fails(Assumption::beta_arcsin_domain));
  // (G.11): cos g/(2 cos g - 1) = 1 + 1/sqrt 2, so |dtheta| > pi / 1.7071 = 1.8403.
  EXPECT_EQ(angle_bounds(p, 0, 1.85).failed, Assumption::delta_theta_range);
  EXPECT_EQ(angle_bounds(p, 0, -1.85).failed, Assumption::delta_theta_range);
  EXPECT_TRUE(angle_bounds(p, 0, 1.83).valid);
  // Inputs.
  EXPECT_EQ(angle_bounds(p, -0.01, 0).failed, Assumption::input_domain);
  EXPECT_EQ(angle_bounds(p, NAN, 0).failed, Assumption::input_domain);
  EXPECT_EQ(angle_bounds(p, 0, INFINITY).failed, Assumption::input_domain);
}

TEST(LegBound, ProofVariantAtTheHandComputedPoint) {
  // (4.51) = (alpha1 + alpha2 + beta)(l + r_T) + delta (l cos(pi/6) + r_T)
  //        = 1.5861647697 * 0.45 + 0.3397654796 * 0.4098076211 = 0.8530126293, the largest term.
  const LegBound b = leg_bound(Parameters{}, Variant::proof, 0.15, 0.2);
  ASSERT_TRUE(b.valid);
  ASSERT_EQ(b.term_count, 5);
  const double knee = 0.3 * std::cos(kPi / 6);
  EXPECT_NEAR(b.terms[0].value, (kAlpha1 + kAlpha2 + kBeta + kDelta) * 0.15, 1e-14);                  // (4.50)
  EXPECT_NEAR(b.terms[1].value, (kAlpha1 + kAlpha2 + kBeta) * 0.45 + kDelta * (knee + 0.15), 1e-14);   // (4.51)
  EXPECT_NEAR(b.terms[1].value, 0.8530126293092595, 1e-13);
  EXPECT_NEAR(b.terms[3].value, 0.15 + (kAlpha1 + kAlpha2 + kDelta + kBeta) * 0.15, 1e-14);           // (4.53)
  EXPECT_NEAR(b.terms[4].value, 0.15 + 2 * std::sin(0.1) * 0.2, 1e-14);                               // (4.54)
  EXPECT_DOUBLE_EQ(b.bound, b.terms[1].value);
  EXPECT_STREQ(b.terms[static_cast<size_t>(b.largest)].equation, "(4.51)");
}

TEST(LegBound, PrintedVariantAtTheHandComputedPoint) {
  // Expression 1 = alpha1 (l + r) + alpha2/2 (l + r) + delta (l cos(pi/6) + r) = 0.5518237062.
  const LegBound b = leg_bound(Parameters{}, Variant::printed, 0.15, 0.2);
  ASSERT_TRUE(b.valid);
  ASSERT_EQ(b.term_count, 3);
  EXPECT_NEAR(b.terms[0].value, 0.551823706159106, 1e-13);
  EXPECT_NEAR(b.terms[1].value, 0.15 + (kAlpha1 + kAlpha2 + kDelta) * 0.15 + kBeta * 0.15, 1e-14);
  EXPECT_NEAR(b.terms[2].value, 0.15 + 2 * std::sin(0.1) * 0.2, 1e-14);
  EXPECT_LT(b.bound, leg_bound(Parameters{}, Variant::proof, 0.15, 0.2).bound);
}

TEST(LegBound, PrintedSpheresDifferWhereThePrintedTextDiffers) {
  Parameters p;
  p.r_T = 0.10;  // so that r_T in the beta term of (4.53) matters
  p.r_F = 0.50;  // and the foot term (4.54) is visible
  const LegBound proof = leg_bound(p, Variant::proof, 0.01, 0.5);
  const LegBound literal = leg_bound(p, Variant::printed_spheres, 0.01, 0.5);
  EXPECT_NEAR(literal.terms[3].value - proof.terms[3].value, proof.angles.beta * (p.r_T - p.r_C), 1e-15);
  EXPECT_NEAR(literal.terms[4].value, 0.01 + 2 * std::sin(0.5) * 0.5, 1e-15);
  EXPECT_NEAR(proof.terms[4].value, 0.01 + 2 * std::sin(0.25) * 0.5, 1e-15);
}

TEST(LegBound, MonotoneInEachArgument) {
  Parameters p;
  p.lambda_max = 5 * kPi / 6;
  for (Variant v : {Variant::proof, Variant::printed, Variant::printed_spheres}) {
    const LegBoundModel m(p, v);
    for (double dtheta : {0.0, 0.01, 0.3, 1.0}) {
      double previous = -1;
      for (double dL = 0; dL <= 0.19; dL += 0.001) {
        const LegBound b = leg_bound(m, dL, dtheta);
        ASSERT_TRUE(b.valid);
        EXPECT_GE(b.bound, previous) << to_string(v) << " dL " << dL;
        previous = b.bound;
      }
    }
    for (double dL : {0.0, 0.01, 0.1}) {
      double previous = -1;
      for (double dtheta = 0; dtheta <= 1.8; dtheta += 0.01) {
        const double value = leg_bound(m, dL, -dtheta).bound;  // only |dtheta| matters
        EXPECT_GE(value, previous) << to_string(v) << " dtheta " << dtheta;
        EXPECT_EQ(value, leg_bound(m, dL, dtheta).bound);
        previous = value;
      }
    }
  }
}

TEST(LegBound, TendsToZero) {
  for (Variant v : {Variant::proof, Variant::printed, Variant::printed_spheres}) {
    EXPECT_EQ(leg_bound(Parameters{}, v, 0, 0).bound, 0);
    const double small = leg_bound(Parameters{}, v, 1e-9, 1e-9).bound;
    EXPECT_GT(small, 0);
    EXPECT_LT(small, 1e-8);
  }
}

TEST(LegBound, InvalidInputsReportTheAssumption) {
  const LegBound b = leg_bound(Parameters{}, Variant::proof, 0.25, 0);
  EXPECT_FALSE(b.valid);
  EXPECT_EQ(b.failed, Assumption::alpha2_arcsin_domain);
  EXPECT_EQ(to_string(b.failed), "E.8");
}

TEST(Variants, ParseAndPrint) {
  for (Variant v : {Variant::proof, Variant::printed, Variant::printed_spheres})
    EXPECT_EQ(parse_variant(to_string(v), "--variant"), v);
  EXPECT_THROW(parse_variant("exact", "--variant"), InputError);
}

}  // namespace
}  // namespace footlab::bounds
