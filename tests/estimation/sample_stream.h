// A noisy sensor stream for tests and benchmarks: the sinusoidal strokes of
// estimation_test_support.h, exact joint accelerations with Gaussian noise added (the paper's
// disturbance), lengths with Gaussian noise, portable noise (sensors/noise.h).
#pragma once

#include <vector>

#include "sensors/noise.h"
#include "estimation_test_support.h"

namespace tiplab {
namespace testing_support {

struct StreamConfig {
  double sample_period = 0.01;   // [s]
  int samples = 300;
  double length_sigma = 1e-4;    // [m]
  double joint_accel_sigma = 2;  // [rad/s^2]
  std::uint64_t seed = 1;
};

struct StreamPoint {
  SensorSample sample;
  Eigen::Vector2d true_zmp;  // exact point-mass ZMP with the links' I alpha (noise-free)
};

// Cap and rod pressures (noise-free, one chamber loaded) of the cylinder forces that drive the
// mechanism state s with the swing: the exact inverse dynamics of the model (point masses and the
// links' I alpha, level fixed base) by virtual work with the kinematics' mass-centre Jacobians,
// F_j = Q_j / (dL_j/dq_j). Sets has_pressures.
void SetInverseDynamicsPressures(const ExcavatorKinematics& kin, const MechanismState& s,
                                 const SwingState& swing, SensorSample* sample);

// The stream's samples carry these pressures too (load_sensing reads them).
std::vector<StreamPoint> MakeNoisyStream(const ExcavatorKinematics& kin,
                                         const StrokeTrajectory& traj, const StreamConfig& cfg);

}  // namespace testing_support
}  // namespace tiplab
