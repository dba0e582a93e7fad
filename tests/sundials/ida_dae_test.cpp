// IdaDae against a closed form: y1' = -k y1, 0 = y2 - y1^2, so y1 = exp(-k t), y2 = exp(-2 k t).
#include "sundials/ida_dae.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tiplab::sundials {
namespace {

constexpr double kRate = 3.0;
constexpr double kTol = 1e-10;
constexpr double kGlobalErr = 1e-7;

IdaDae::ResidualFn DecayResidual() {
  return [](double, const double* y, const double* yp, double* r) {
    r[0] = yp[0] + kRate * y[0];
    r[1] = y[1] - y[0] * y[0];
  };
}

IdaDae::Options TightOptions() {
  IdaDae::Options opt;
  opt.rtol = kTol;
  opt.atol = kTol;
  opt.differential_id = {1.0, 0.0};
  return opt;
}

TEST(IdaDaeTest, ConsistentStartMatchesClosedForm) {
  IdaDae solver(2, DecayResidual(), TightOptions());
  const double y0[2] = {1.0, 1.0};
  const double yp0[2] = {-kRate, -2.0 * kRate};
  solver.Initialize(0.0, y0, yp0);
  double y[2], yp[2];
  solver.AdvanceTo(1.0, y, yp);
  EXPECT_NEAR(y[0], std::exp(-kRate), kGlobalErr);
  EXPECT_NEAR(y[1], std::exp(-2.0 * kRate), kGlobalErr);
  EXPECT_NEAR(yp[0], -kRate * std::exp(-kRate), 1e-5);
  EXPECT_GT(solver.stats().steps, 0);
}

TEST(IdaDaeTest, CalcConsistentInitialValuesRepairsAlgebraicPart) {
  IdaDae::Options opt = TightOptions();
  opt.suppress_algebraic_error = true;
  IdaDae solver(2, DecayResidual(), opt);
  double y[2] = {2.0, 0.0};  // y2 should be 4
  double yp[2] = {0.0, 0.0};
  solver.Initialize(0.0, y, yp);
  solver.CalcConsistentInitialValues(0.1, y, yp);
  EXPECT_NEAR(y[0], 2.0, 1e-14);
  EXPECT_NEAR(y[1], 4.0, 1e-8);
  EXPECT_NEAR(yp[0], -2.0 * kRate, 1e-8);
  solver.AdvanceTo(0.5, y, yp);
  EXPECT_NEAR(y[0], 2.0 * std::exp(-0.5 * kRate), kGlobalErr);
  EXPECT_NEAR(y[1], 4.0 * std::exp(-kRate), 1e-6);
}

TEST(IdaDaeTest, UserJacobianGivesSameSolution) {
  IdaDae::Options opt = TightOptions();
  opt.jacobian = [](double, double cj, const double* y, const double*, const double*,
                    double* jac) {
    jac[0] = cj + kRate;   // dr0/dy0 + cj dr0/dyp0
    jac[1] = -2.0 * y[0];  // dr1/dy0
    jac[2] = 0.0;          // dr0/dy1
    jac[3] = 1.0;          // dr1/dy1
  };
  IdaDae solver(2, DecayResidual(), opt);
  const double y0[2] = {1.0, 1.0};
  const double yp0[2] = {-kRate, -2.0 * kRate};
  solver.Initialize(0.0, y0, yp0);
  double y[2], yp[2];
  solver.AdvanceTo(1.0, y, yp);
  EXPECT_NEAR(y[0], std::exp(-kRate), kGlobalErr);
  EXPECT_NEAR(y[1], std::exp(-2.0 * kRate), kGlobalErr);
  EXPECT_EQ(solver.stats().jacobian_rhs_evaluations, 0);
  EXPECT_GT(solver.stats().jacobian_evaluations, 0);
}

TEST(IdaDaeTest, SuppressWithoutIdIsAnError) {
  IdaDae::Options opt;
  opt.suppress_algebraic_error = true;
  EXPECT_THROW(IdaDae(2, DecayResidual(), opt), SolverError);
}

}  // namespace
}  // namespace tiplab::sundials
