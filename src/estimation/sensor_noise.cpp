#include "estimation/sensor_noise.h"

namespace tiplab {

SensorSample AddNoise(const SensorSample& exact, const SensorNoise& n, PortableRng* rng) {
  SensorSample s = exact;
  for (int k = 0; k < 3; ++k) s.length[k] += n.length_sigma * rng->standardNormal();
  for (int k = 0; k < 3; ++k) s.stroke_accel[k] += n.stroke_accel_sigma * rng->standardNormal();
  for (int k = 0; k < 3; ++k) s.joint_accel[k] += n.joint_accel_sigma * rng->standardNormal();
  s.swing.angle += n.swing_angle_sigma * rng->standardNormal();
  s.swing.rate += n.swing_rate_sigma * rng->standardNormal();
  s.swing.accel += n.swing_accel_sigma * rng->standardNormal();
  s.imu.pitch += n.imu_angle_sigma * rng->standardNormal();
  s.imu.roll += n.imu_angle_sigma * rng->standardNormal();
  s.imu.pitch_rate += n.imu_rate_sigma * rng->standardNormal();
  s.imu.roll_rate += n.imu_rate_sigma * rng->standardNormal();
  return s;
}

}  // namespace tiplab
