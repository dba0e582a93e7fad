#include "estimation/stroke_kalman.h"

namespace tiplab {

StrokeKalman::StrokeKalman(double t, double q) {
  f_ << 1, t, 0.5 * t * t, 0, 1, t, 0, 0, 1;
  const double t2 = t * t, t3 = t2 * t, t4 = t3 * t, t5 = t4 * t;
  q_ << t5 / 20, t4 / 8, t3 / 6, t4 / 8, t3 / 3, t2 / 2, t3 / 6, t2 / 2, t;
  q_ *= q;
  initialise(0, 1, 1, 1);
}

void StrokeKalman::initialise(double length, double var_length, double var_rate,
                              double var_accel) {
  x_ << length, 0, 0;
  p_.setZero();
  p_.diagonal() << var_length, var_rate, var_accel;
}

void StrokeKalman::predict() {
  x_ = f_ * x_;
  p_ = f_ * p_ * f_.transpose() + q_;
}

void StrokeKalman::measure(int index, double z, double r) {
  // K = P H^T / (H P H^T + r); x += K (z - x_i); P -= K H P.
  const Eigen::Vector3d ph = p_.col(index);
  const double s = ph[index] + r;
  const Eigen::Vector3d k = ph / s;
  x_ += k * (z - x_[index]);
  p_ -= k * ph.transpose();
  p_ = 0.5 * (p_ + p_.transpose()).eval();
}

}  // namespace tiplab
