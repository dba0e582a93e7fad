// Andrews' squeezing mechanism integrated directly from the published equations
// (andrews_equations.h) by the isolated IDA (tiplab_sundials), in index-1 form: the position
// constraint g(q) = 0 is replaced by the acceleration constraint
//   q' = v,   M(q) v' = f(q, v) - G(q)^T lambda,   G(q) v' + bias(q, v) = 0,
// unknowns y = (q[7], v[7], lambda[6]); lambda is algebraic (index 1) and left out of the local
// error test (IDASetSuppressAlg; with it in, rtol = 1e-12 took 50x more steps and lost
// accuracy). The index-1 form lets g and G v drift; at every output time where |g|_inf exceeds
// projection_threshold, q is projected onto g = 0 and v onto G v = 0 (minimum-norm corrections)
// and IDA restarts there, so the output grid is part of the method.
// The drift-free index-2 alternative is andrews_ida_ggl.h.
#pragma once

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

struct IdaRunOptions {
  double rtol = 1e-10;  // relative tolerance
  double atol = 1e-10;  // absolute tolerance of q (rad), v (rad/s) and lambda (N)
  double projection_threshold = 1e-10;  // m; |g|_inf above which the state is projected
  double end_time = kAndrewsEndTime;
  int output_intervals = 300;
};

AndrewsTrajectory RunAndrewsIda(const AndrewsParameters& p, const IdaRunOptions& options);

}  // namespace tiplab::validation
