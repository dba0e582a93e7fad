// IDA's variable-order BDF method for implicit DAEs F(t, y, y') = 0, behind a header without
// SUNDIALS types. Newton iteration with a dense direct linear solver; the iteration matrix
// dF/dy + cj dF/dy' is a difference quotient unless a callback is given.
//
// Callbacks receive plain arrays of length n. A callback that throws stops the integration; the
// exception is rethrown from the call that was running. One object per thread.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "sundials/export.h"
#include "sundials/solver_error.h"
#include "sundials/solver_stats.h"

namespace tiplab::sundials {

class TIPLAB_SUNDIALS_API IdaDae {
 public:
  // r = F(t, y, yp).
  using ResidualFn =
      std::function<void(double t, const double* y, const double* yp, double* r)>;
  // jac(i, j) = dF_i/dy_j + cj dF_i/dyp_j, stored column-major in jac[i + j*n]; r = F(t, y, yp).
  using JacobianFn = std::function<void(double t, double cj, const double* y, const double* yp,
                                        const double* r, double* jac)>;

  struct Options {
    double rtol = 1e-6;                   // relative tolerance
    double atol = 1e-9;                   // absolute tolerance (all components)
    std::vector<double> atol_vector;      // per-component absolute tolerances; overrides atol
    // 1 for a differential component (y' appears in F), 0 for an algebraic one. Needed by
    // suppress_algebraic_error and CalcConsistentInitialValues; empty: all differential.
    std::vector<double> differential_id;
    // Leave algebraic components out of the local error test (recommended for index-2 systems).
    bool suppress_algebraic_error = false;
    long max_steps = 100000;              // internal steps per AdvanceTo call
    int max_order = 5;                    // BDF order limit, 1..5
    double initial_step = 0.0;            // 0: IDA's estimate
    double max_step = 0.0;                // 0: unlimited
    JacobianFn jacobian;                  // empty: difference-quotient iteration matrix
  };

  IdaDae(int n, ResidualFn residual, Options options);
  ~IdaDae();
  IdaDae(const IdaDae&) = delete;
  IdaDae& operator=(const IdaDae&) = delete;

  // Start at t0 with y0[n], yp0[n] (consistent, or corrected next by
  // CalcConsistentInitialValues).
  void Initialize(double t0, const double* y0, const double* yp0);
  // IDACalcIC(IDA_YA_YDP_INIT): keep the differential components of y, compute the algebraic
  // components of y and the derivatives y' of the differential ones so that F = 0. t_first_out
  // is the first output time (sets the direction and scale). Writes the corrected values into
  // y[n], yp[n]. Call after Initialize, before the first AdvanceTo. Needs differential_id.
  void CalcConsistentInitialValues(double t_first_out, double* y, double* yp);
  // Integrate to t_out (never beyond it); write y(t_out), y'(t_out) into y_out[n], yp_out[n].
  void AdvanceTo(double t_out, double* y_out, double* yp_out);

  int size() const;
  double time() const;  // time of the last output
  SolverStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tiplab::sundials
