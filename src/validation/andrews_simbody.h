// Andrews' squeezing mechanism as a Simbody multibody system: seven planar rigid bodies on Pin
// mobilizers (mobilizer angles are exactly the benchmark coordinates q), the three closures of
// loop point E by two Constraint::PointInPlane each (six equations, the minimum), the spring
// C-D as Force::TwoPointLinearSpring and the motor torque as Force::MobilityConstantForce on
// crank 1. No gravity. Assembled to the published consistent initial values.
#pragma once

#include "validation/andrews_parameters.h"
#include "validation/andrews_trajectory.h"

namespace tiplab::validation {

// kIsolatedCvodeBdf: tiplab_sundials::CvodeBdf drives the Simbody system (state y = (q, u),
// y' from realize(Acceleration)) with Simbody's projectQ/projectU as CVODE's projection.
enum class SimbodyIntegratorKind { kRungeKuttaMerson, kCPodesBdf, kIsolatedCvodeBdf };

struct SimbodyRunOptions {
  SimbodyIntegratorKind integrator = SimbodyIntegratorKind::kRungeKuttaMerson;
  double accuracy = 1e-10;   // Integrator::setAccuracy; CVODE rtol = atol
  double end_time = kAndrewsEndTime;
  int output_intervals = 300;
};

// Integrates from the published initial state; q, v at the output times.
AndrewsTrajectory RunAndrewsSimbody(const AndrewsParameters& p, const SimbodyRunOptions& options);

// q'' at the assembled initial state, from Simbody's forward dynamics (rad/s^2).
Angles CalcAndrewsSimbodyInitialAccelerations(const AndrewsParameters& p);

}  // namespace tiplab::validation
