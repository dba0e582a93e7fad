// CvodeBdf against closed forms: stiff linear decay, and a rotation kept on the unit circle by
// the projection callback.
#include "sundials/cvode_bdf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace tiplab::sundials {
namespace {

// Global error of a BDF run at rtol = atol = 1e-10 stays within a few hundred tolerances.
constexpr double kTol = 1e-10;
constexpr double kGlobalErr = 1e-7;

TEST(CvodeBdfTest, StiffDecayMatchesExponentials) {
  const double rates[3] = {1.0, 100.0, 1e4};
  CvodeBdf::Options opt;
  opt.rtol = kTol;
  opt.atol = kTol;
  CvodeBdf solver(3, [&](double, const double* y, double* yd) {
    for (int i = 0; i < 3; ++i) yd[i] = -rates[i] * y[i];
  }, opt);
  const double y0[3] = {1.0, 2.0, 3.0};
  solver.Initialize(0.0, y0);
  double y[3];
  solver.AdvanceTo(0.5, y);
  EXPECT_DOUBLE_EQ(solver.time(), 0.5);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(y[i], y0[i] * std::exp(-rates[i] * 0.5), kGlobalErr) << "component " << i;
  }
  const SolverStats s = solver.stats();
  EXPECT_GT(s.steps, 0);
  EXPECT_GT(s.rhs_evaluations, s.steps);
  EXPECT_GT(s.jacobian_evaluations, 0);
}

TEST(CvodeBdfTest, UserJacobianGivesSameSolution) {
  CvodeBdf::Options opt;
  opt.rtol = kTol;
  opt.atol = kTol;
  opt.jacobian = [](double, const double*, const double*, double* jac) { jac[0] = -50.0; };
  CvodeBdf solver(1, [](double, const double* y, double* yd) { yd[0] = -50.0 * y[0]; }, opt);
  const double y0 = 1.0;
  solver.Initialize(0.0, &y0);
  double y = 0.0;
  solver.AdvanceTo(0.1, &y);
  EXPECT_NEAR(y, std::exp(-5.0), kGlobalErr);
  EXPECT_EQ(solver.stats().jacobian_rhs_evaluations, 0);
}

TEST(CvodeBdfTest, ProjectionKeepsRotationOnUnitCircle) {
  CvodeBdf::Options opt;
  opt.rtol = 1e-6;
  opt.atol = 1e-6;
  // Correction onto |y| = 1 along the radius; error estimate: drop its radial part.
  opt.projection = [](double, const double* y, double* corr, double, double* err) {
    const double r = std::hypot(y[0], y[1]);
    corr[0] = y[0] / r - y[0];
    corr[1] = y[1] / r - y[1];
    if (err) {
      const double radial = (err[0] * y[0] + err[1] * y[1]) / (r * r);
      err[0] -= radial * y[0];
      err[1] -= radial * y[1];
    }
  };
  CvodeBdf solver(2, [](double, const double* y, double* yd) {
    yd[0] = -y[1];
    yd[1] = y[0];
  }, opt);
  const double y0[2] = {1.0, 0.0};
  solver.Initialize(0.0, y0);
  double y[2];
  for (int k = 1; k <= 20; ++k) {
    solver.AdvanceTo(k, y);
    EXPECT_NEAR(std::hypot(y[0], y[1]), 1.0, 1e-12) << "t = " << k;
  }
  EXPECT_NEAR(y[0], std::cos(20.0), 1e-3);
  EXPECT_GT(solver.stats().projections, 0);
}

TEST(CvodeBdfTest, CallbackExceptionIsRethrown) {
  CvodeBdf solver(1, [](double t, const double*, double* yd) {
    if (t > 0.5) throw std::runtime_error("rhs gave up");
    yd[0] = 1.0;
  }, CvodeBdf::Options{});
  const double y0 = 0.0;
  solver.Initialize(0.0, &y0);
  double y = 0.0;
  EXPECT_THROW(
      {
        try {
          solver.AdvanceTo(1.0, &y);
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "rhs gave up");
          throw;
        }
      },
      std::runtime_error);
}

TEST(CvodeBdfTest, RejectsWrongToleranceLength) {
  CvodeBdf::Options opt;
  opt.atol_vector = {1e-6};
  EXPECT_THROW(CvodeBdf(2, [](double, const double*, double*) {}, opt), SolverError);
}

}  // namespace
}  // namespace tiplab::sundials
