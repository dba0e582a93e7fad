// Andrews' squeezing mechanism integrated directly from the published equations
// (andrews_equations.h) by the isolated IDA in the stabilised index-2 form of Gear, Gupta and
// Leimkuhler (GGL):
//   q' = v - G(q)^T mu,   M(q) v' = f(q, v) - G(q)^T lambda,   g(q) = 0,   G(q) v = 0,
// unknowns y = (q[7], v[7], lambda[6], mu[6]); mu vanishes on the exact solution and keeps both
// the position and the velocity constraints satisfied, so there is no drift and no projection.
// lambda and mu are algebraic (index 2) and left out of IDA's local error test.
//
// Their absolute tolerance still enters IDA's Newton convergence test: held to the accuracy of
// q and v, the Newton iteration failed at t = 0 (IDA_CONV_FAIL, h -> 5e-18) at every tolerance
// tried; with atol_algebraic >= 1e2 (1e4 at rtol 1e-12) it converges, with IDA's own
// difference-quotient iteration matrix.
#pragma once

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

struct IdaGglRunOptions {
  double rtol = 1e-10;            // relative tolerance
  double atol = 1e-10;            // absolute tolerance of q (rad) and v (rad/s)
  double atol_algebraic = 1e6;    // absolute tolerance of lambda (N) and mu (rad s); see above
  double end_time = kAndrewsEndTime;
  int output_intervals = 300;
};

AndrewsTrajectory RunAndrewsIdaGgl(const AndrewsParameters& p, const IdaGglRunOptions& options);

}  // namespace tiplab::validation
