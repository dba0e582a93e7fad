// CVODE's variable-order BDF method for y' = f(t, y), behind a header without SUNDIALS types.
// Newton iteration with a dense direct linear solver; the Jacobian is a difference quotient
// unless a callback is given. Optional projection (CVodeSetProjFn) keeps invariants such as
// position constraints from drifting.
//
// Callbacks receive plain arrays of length n (the Jacobian: n*n, column-major). A callback that
// throws stops the integration; the exception is rethrown from the call that was running.
// One object per thread; objects are independent.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "sundials/export.h"
#include "sundials/solver_error.h"
#include "sundials/solver_stats.h"

namespace tiplab::sundials {

class TIPLAB_SUNDIALS_API CvodeBdf {
 public:
  // ydot = f(t, y).
  using RhsFn = std::function<void(double t, const double* y, double* ydot)>;
  // J(i, j) = d f_i / d y_j, stored column-major in jac[i + j*n]; fy = f(t, y).
  using JacobianFn =
      std::function<void(double t, const double* y, const double* fy, double* jac)>;
  // Projection after each step (CVODE's CVProjFn): write into corr the correction that moves
  // y onto the constraint manifold (to accuracy eps). If err is not null, replace err (the
  // local error estimate) by its projection onto the manifold's tangent space.
  using ProjectionFn = std::function<void(double t, const double* y, double* corr, double eps,
                                          double* err)>;

  struct Options {
    double rtol = 1e-6;                // relative tolerance
    double atol = 1e-9;                // absolute tolerance (all components)
    std::vector<double> atol_vector;   // per-component absolute tolerances; overrides atol
    long max_steps = 100000;           // internal steps per AdvanceTo call
    int max_order = 5;                 // BDF order limit, 1..5
    double initial_step = 0.0;         // 0: CVODE's estimate
    double max_step = 0.0;             // 0: unlimited
    JacobianFn jacobian;               // empty: difference-quotient Jacobian
    ProjectionFn projection;           // empty: no projection
    // true: every AdvanceTo stops CVODE's step at t_out (a stop time), so the output times cut
    // the steps. false: CVODE steps past t_out as its error control allows and interpolates
    // y(t_out) from its history (CV_NORMAL without a stop time): the output rate then does not
    // change the step sequence.
    bool stop_at_output = true;
  };

  CvodeBdf(int n, RhsFn rhs, Options options);
  ~CvodeBdf();
  CvodeBdf(const CvodeBdf&) = delete;
  CvodeBdf& operator=(const CvodeBdf&) = delete;

  // Start (or restart, e.g. after a discontinuity) at t0 with state y0[n].
  void Initialize(double t0, const double* y0);
  // Integrate to t_out (never beyond it when options.stop_at_output; else possibly beyond it,
  // interpolating) and write y(t_out) into y_out[n].
  void AdvanceTo(double t_out, double* y_out);

  int size() const;
  double time() const;  // time of the last output
  SolverStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiplab::sundials
