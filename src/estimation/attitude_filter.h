// Undercarriage attitude from a raw MEMS IMU on U (the `realistic` sensor set, which reports no
// attitude): a complementary filter. The accelerometer's tilt, valid when U hardly accelerates
// (f_U = R_UW (a - g) ~ R_UW (0, 0, g)):
//   pitch_acc = atan2(-f_x, sqrt(f_y^2 + f_z^2)),  roll_acc = atan2(f_y, f_z)
// (R_WU = Rz(yaw) Ry(pitch) Rx(roll), sensor_sample.h), and the gyro's angle rates
//   roll' = p + (q sin(roll) + r cos(roll)) tan(pitch),  pitch' = q cos(roll) - r sin(roll)
// are blended: x_k = a (x_{k-1} + T x') + (1 - a) x_acc, a = tau / (tau + T). Low frequencies
// come from gravity, high ones from the gyro; tau [s] sets the crossover.
#pragma once

#include "estimation/sensor_sample.h"

namespace tiplab {

class AttitudeFilter {
 public:
  AttitudeFilter(double time_constant, double sample_period);
  // The attitude (pitch, roll relative to gravity) and its rates after this reading.
  ImuSample step(const RawImuSample& imu);
  void reset() { started_ = false; }

 private:
  double a_ = 0, period_ = 0;
  bool started_ = false;
  ImuSample x_;
};

}  // namespace tiplab
