// Work counters of a tiplab_sundials solver run since the last Initialize.
#pragma once

namespace tiplab::sundials {

struct SolverStats {
  long steps = 0;                    // internal steps taken
  long rhs_evaluations = 0;          // f (CVODE) or residual (IDA) calls by the integrator
  long jacobian_rhs_evaluations = 0; // extra f / residual calls for difference-quotient Jacobians
  long jacobian_evaluations = 0;     // Jacobian (re)computations
  long error_test_failures = 0;      // steps rejected by the local error test
  long nonlinear_iterations = 0;     // Newton iterations
  long nonlinear_convergence_failures = 0;
  long projections = 0;              // projection calls (CVODE with a projection only)
  int last_order = 0;                // method order used on the last step
  double last_step = 0.0;            // size of the last step, s
};

}  // namespace tiplab::sundials
