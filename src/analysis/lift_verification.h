// The static tipping load of the lift chart checked against the ground truth: the machine holds
// the posture that puts C4 on the load point (kinematic drive, swing locked over the front or
// the side), a vertical load on C4 grows slowly from zero,
//   F(t) = overload * W_static * t / duration,
// and the simulated tipping load is the load at the point of no return: the first instant at
// which the weight of the machine and the load tip it about the tipping line (their moment about
// the current edge line of the track, from Simbody's positions, changes sign; reference-data
// s. 8, with the load counted as a weight).
//
// The derived bound. Rotated by a tilt theta about its tipping line, the machine's mass centre
// (lever a inside the line, height h_c above it) and the load point (lever b beyond it, height
// h_l) balance at W(theta) = M g (a cos theta - h_c sin theta) / (b cos theta + h_l sin theta),
// so |W(0) - W(theta)| <= W(0) tan|theta| (|h_c| / a + |h_l| / b) to first order (a load
// point below the line, h_l < 0, moves towards it as the machine tilts, and W may then rise).
// Ground compliance enters through the tilt and the sinkage d of the edge, which lowers the
// line (h -> h + d).
// Numerics add the record spacing (the crossing is interpolated between records) and the
// integrator's accuracy: 0.2 % of W(0) covers both at the defaults (measured margin in
// docs/model.md).
#pragma once

#include <string>

#include "analysis/lift_chart.h"

namespace tiplab {

struct LiftVerificationOptions {
  double duration = 10.0;          // load ramp from zero [s]
  double overload = 1.3;           // the ramp ends at this multiple of the static tipping load
  double settle_time = 1.0;        // unloaded settling before the ramp [s]
  double output_rate = 500;        // records per second [Hz]
  double numerical_margin = 2e-3;  // relative allowance for interpolation and accuracy [-]
};

struct LiftVerification {
  LiftPointResult static_result;   // tipping load with the bucket on (the simulated machine)
  bool reached = false;            // the point of no return was passed
  double simulated_load = 0;       // load at the point of no return [N]
  double time = 0;                 // when [s]
  double tilt = 0;                 // rotation about the tipping line then [rad]
  double edge_sinkage = 0;         // depth of the tipping edge below the ground plane then [m]
  double bound = 0;                // |W_sim - W_static| allowed by the derivation above [N]
  double relative_difference = 0;  // (W_sim - W_static) / W_static
  double wall_seconds = 0;
  std::string failure;  // why not reached (simulation failed, never tipped)
};

// Throws InputError when the load point is out of reach or cannot tip the machine.
LiftVerification VerifyTippingLoad(const ExcavatorModel& model, double radius, double height,
                                   LiftDirection direction, const LiftVerificationOptions& options);

}  // namespace tiplab
