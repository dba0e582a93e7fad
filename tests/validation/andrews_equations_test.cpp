// The published Andrews equations (andrews_equations.h): consistency of the initial values,
// the constraint Jacobian and bias against finite differences, and the initial accelerations
// and multipliers against reference-data.md section 5.
#include "validation/andrews_equations.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>

#include "validation/andrews_reference.h"

namespace tiplab::validation {
namespace {

// Central differences with h = 1e-6 rad are good to about h^2 * |g'''| ~ 1e-13 m for this
// 0.1 m mechanism; allow 1e-9 (relative to entries of order 0.03).
constexpr double kFdStep = 1e-6;
constexpr double kFdTol = 1e-9;
// The published q'' and lambda carry 18 digits; our 13x13 solve loses about 4 to conditioning.
constexpr double kAccelRel = 1e-10;

Vector7 Q0() { return Eigen::Map<const Vector7>(kAndrewsQ0.data()); }
// A generic state away from the start, to test the derivatives where nothing vanishes.
Vector7 SomeQ() { return Q0() + Vector7(0.3, -0.2, 0.1, 0.05, -0.07, 0.04, 0.02); }
Vector7 SomeV() { return Vector7(1000.0, -1200.0, 10.0, 20.0, 0.5, -20.0, 0.3); }

TEST(AndrewsEquationsTest, PublishedInitialValuesAreConsistent) {
  EXPECT_LT(CalcAndrewsConstraints(AndrewsParameters{}, Q0()).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(AndrewsEquationsTest, ConstraintJacobianMatchesFiniteDifferences) {
  const AndrewsParameters p;
  const Matrix67 gq = CalcAndrewsConstraintJacobian(p, SomeQ());
  for (int j = 0; j < 7; ++j) {
    Vector7 dq = Vector7::Zero();
    dq[j] = kFdStep;
    const Vector6 fd = (CalcAndrewsConstraints(p, SomeQ() + dq) -
                        CalcAndrewsConstraints(p, SomeQ() - dq)) / (2 * kFdStep);
    EXPECT_LT((fd - gq.col(j)).cwiseAbs().maxCoeff(), kFdTol) << "column " << j;
  }
}

TEST(AndrewsEquationsTest, ConstraintBiasMatchesFiniteDifferences) {
  const AndrewsParameters p;
  // bias = (dG/dt) v = d/ds [G(q + s v) v] at s = 0.
  const double h = kFdStep / SomeV().norm();
  const Vector6 fd = (CalcAndrewsConstraintJacobian(p, SomeQ() + h * SomeV()) * SomeV() -
                      CalcAndrewsConstraintJacobian(p, SomeQ() - h * SomeV()) * SomeV()) /
                     (2 * h);
  const Vector6 bias = CalcAndrewsConstraintBias(p, SomeQ(), SomeV());
  EXPECT_LT((fd - bias).cwiseAbs().maxCoeff(), 1e-6 * bias.cwiseAbs().maxCoeff());
}

TEST(AndrewsEquationsTest, InitialAccelerationsMatchPublishedValues) {
  const AndrewsAccelerations a =
      CalcAndrewsAccelerations(AndrewsParameters{}, Q0(), Vector7::Zero());
  EXPECT_NEAR(a.qdd[0], kAndrewsQdd0[0], kAccelRel * std::abs(kAndrewsQdd0[0]));
  EXPECT_NEAR(a.qdd[1], kAndrewsQdd0[1], kAccelRel * std::abs(kAndrewsQdd0[1]));
  for (int i = 2; i < 7; ++i) EXPECT_NEAR(a.qdd[i], 0.0, 1e-8) << "q''" << i + 1;
  EXPECT_NEAR(a.lambda[0], kAndrewsLambda0[0], kAccelRel * std::abs(kAndrewsLambda0[0]));
  EXPECT_NEAR(a.lambda[1], kAndrewsLambda0[1], kAccelRel * std::abs(kAndrewsLambda0[1]));
  for (int i = 2; i < 6; ++i) EXPECT_NEAR(a.lambda[i], 0.0, 1e-10) << "lambda" << i + 1;
}

TEST(AndrewsEquationsTest, MassMatrixIsSymmetricPositiveDefinite) {
  const Matrix7 m = CalcAndrewsMassMatrix(AndrewsParameters{}, SomeQ());
  EXPECT_EQ((m - m.transpose()).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Matrix7>(m).eigenvalues().minCoeff(), 0.0);
}

}  // namespace
}  // namespace tiplab::validation
