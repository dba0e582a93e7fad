// Measurement noise for experiments: turns an exact SensorSample (from the ground truth) into a
// measured one by adding independent Gaussian noise from a PortableRng (portable, seeded per
// case with DeriveSeed). Noise is drawn in a fixed order per sample (lengths 0-2, stroke
// accelerations 0-2, joint accelerations 0-2, swing angle, rate, acceleration, IMU pitch, roll,
// pitch rate, roll rate), always all of them, so streams stay aligned whatever is enabled.
#pragma once

#include "estimation/noise.h"
#include "estimation/sensor_sample.h"

namespace tiplab {

struct SensorNoise {
  double length_sigma = 0;        // [m]
  double stroke_accel_sigma = 0;  // [m/s^2]
  double joint_accel_sigma = 0;   // [rad/s^2] (the paper's Gaussian acceleration noise)
  double swing_angle_sigma = 0;   // [rad]
  double swing_rate_sigma = 0;    // [rad/s]
  double swing_accel_sigma = 0;   // [rad/s^2]
  double imu_angle_sigma = 0;     // [rad]
  double imu_rate_sigma = 0;      // [rad/s]
};

SensorSample AddNoise(const SensorSample& exact, const SensorNoise& noise, PortableRng* rng);

}  // namespace tiplab
