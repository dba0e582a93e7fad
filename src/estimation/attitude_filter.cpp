#include "estimation/attitude_filter.h"

#include <cmath>

namespace tiplab {

AttitudeFilter::AttitudeFilter(double time_constant, double sample_period)
    : a_(time_constant / (time_constant + sample_period)), period_(sample_period) {}

ImuSample AttitudeFilter::step(const RawImuSample& imu) {
  const Eigen::Vector3d& f = imu.specific_force;
  const Eigen::Vector3d& w = imu.angular_rate;
  const double pitch_acc = std::atan2(-f.x(), std::hypot(f.y(), f.z()));
  const double roll_acc = std::atan2(f.y(), f.z());
  if (!started_) {
    x_ = ImuSample{pitch_acc, roll_acc, 0.0, 0.0};
    started_ = true;
  }
  const double sr = std::sin(x_.roll), cr = std::cos(x_.roll);
  const double qr = w.y() * sr + w.z() * cr;
  x_.roll_rate = w.x() + qr * std::tan(x_.pitch);
  x_.pitch_rate = w.y() * cr - w.z() * sr;
  x_.pitch = a_ * (x_.pitch + period_ * x_.pitch_rate) + (1 - a_) * pitch_acc;
  x_.roll = a_ * (x_.roll + period_ * x_.roll_rate) + (1 - a_) * roll_acc;
  return x_;
}

}  // namespace tiplab
