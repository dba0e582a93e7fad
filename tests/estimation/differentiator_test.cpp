#include "estimation/differentiator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tiplab {
namespace {

constexpr double kT = 0.01;  // sample period [s]
// Weights scale as 1/T^2 = 1e4 on values of order 1: allow round-off of that size.
constexpr double kTol = 1e-7;

double Poly(const double* c, int n, double t) {
  double v = 0;
  for (int k = n - 1; k >= 0; --k) v = v * t + c[k];
  return v;
}

// Feeds p(t) = sum c_k t^k sampled at n T and checks both derivatives at the last sample.
void ExpectExactOn(const DifferentiatorConfig& cfg, int degree_d1, int degree_d2) {
  const double c[5] = {0.3, -1.7, 2.5, -4.0, 6.0};
  Differentiator d(cfg, kT);
  const int degree = std::max(degree_d1, degree_d2);
  Differentiator::Output out;
  double t = 0;
  for (int n = 0; n < 80; ++n) {
    t = 0.5 + n * kT;
    out = d.step(Poly(c, degree + 1, t));
  }
  // Exact derivative of the polynomial of the tested degree.
  auto deriv = [&](int deg, int order) {
    double v = 0;
    for (int k = order; k <= deg; ++k) {
      const double f = order == 1 ? k : k * (k - 1);
      v += f * c[k] * std::pow(t, k - order);
    }
    return v;
  };
  if (degree_d1 == degree) {
    EXPECT_NEAR(out.d1, deriv(degree, 1), kTol) << DiffMethodName(cfg.method);
  }
  if (degree_d2 == degree) {
    EXPECT_NEAR(out.d2, deriv(degree, 2), kTol) << DiffMethodName(cfg.method);
  }
}

TEST(Differentiator, BackwardExactOnLinearAndQuadratic) {
  DifferentiatorConfig cfg;
  cfg.method = DiffMethod::kBackward;
  ExpectExactOn(cfg, 1, 0);  // first derivative: exact on lines
  ExpectExactOn(cfg, 0, 2);  // second derivative: exact on quadratics
}

TEST(Differentiator, OneSided2ExactOnQuadraticAndCubic) {
  DifferentiatorConfig cfg;
  cfg.method = DiffMethod::kOneSided2;
  ExpectExactOn(cfg, 2, 0);
  ExpectExactOn(cfg, 0, 3);
}

TEST(Differentiator, SavitzkyGolayExactOnItsOrder) {
  DifferentiatorConfig cfg;
  cfg.method = DiffMethod::kSavitzkyGolay;
  cfg.window = 9;
  cfg.order = 3;
  ExpectExactOn(cfg, 3, 3);
}

TEST(Differentiator, OneSidedStencilsAreTheClassicFormulas) {
  const auto w1 = FitDerivativeWeights(3, 2, 1, 1.0);
  EXPECT_NEAR(w1[0], 1.5, 1e-13);
  EXPECT_NEAR(w1[1], -2.0, 1e-13);
  EXPECT_NEAR(w1[2], 0.5, 1e-13);
  const auto w2 = FitDerivativeWeights(4, 3, 2, 1.0);
  const double expect[4] = {2.0, -5.0, 4.0, -1.0};
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(w2[j], expect[j], 1e-12) << j;
}

TEST(Differentiator, StartsAtRest) {
  Differentiator d(DifferentiatorConfig{}, kT);
  const auto out = d.step(3.0);
  EXPECT_EQ(out.d1, 0.0);
  EXPECT_EQ(out.d2, 0.0);
}

TEST(Differentiator, RejectsImpossibleFits) {
  DifferentiatorConfig cfg;
  cfg.method = DiffMethod::kSavitzkyGolay;
  cfg.window = 3;
  cfg.order = 3;
  EXPECT_THROW(Differentiator(cfg, kT), std::invalid_argument);
  EXPECT_THROW(ParseDiffMethod("central"), std::invalid_argument);
}

}  // namespace
}  // namespace tiplab
