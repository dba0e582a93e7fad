// Andrews' squeezing mechanism from the published equations as an ODE on (q, v), integrated by
// the isolated CVODE BDF (tiplab_sundials::CvodeBdf) with projection onto the constraints after
// every step: v' = q'' from the index-1 acceleration problem (andrews_equations.h), and CVODE's
// projection callback moves q onto g(q) = 0 and v onto G(q) v = 0 (minimum-norm corrections),
// projecting the local error estimate onto the same tangent space. The pattern a Simbody-free
// CVODE integration of a constrained mechanism would follow.
#pragma once

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

struct CvodeRunOptions {
  double rtol = 1e-10;  // relative tolerance
  double atol = 1e-10;  // absolute tolerance, rad and rad/s
  double end_time = kAndrewsEndTime;
  int output_intervals = 300;
};

AndrewsTrajectory RunAndrewsCvode(const AndrewsParameters& p, const CvodeRunOptions& options);

}  // namespace tiplab::validation
