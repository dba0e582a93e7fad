// Kalman filter of one cylinder's stroke: state x = (L, L', L'') [m, m/s, m/s^2], constant-
// acceleration model driven by white jerk of spectral density q [m^2/s^5]:
//   x[n+1] = F x[n] + w,  F = [1 T T^2/2; 0 1 T; 0 0 1],
//   Q = q [T^5/20 T^4/8 T^3/6; T^4/8 T^3/3 T^2/2; T^3/6 T^2/2 T]   (exact discretisation).
// Scalar measurements of L (every sample) and, when present, of L'' are fused one after the
// other (Joseph-free symmetric update, P kept symmetric by construction). Fixed-size, no heap.
#pragma once

#include <Eigen/Dense>

namespace tiplab {

class StrokeKalman {
 public:
  StrokeKalman(double sample_period, double jerk_psd);
  // Starts at x = (length, 0, 0) with covariance diag(var_length, var_rate, var_accel).
  void initialise(double length, double var_length, double var_rate, double var_accel);
  void predict();
  // Measurement z = H x + v, var(v) = r, H = e_index (0 length, 2 acceleration).
  void measure(int index, double z, double r);
  const Eigen::Vector3d& state() const { return x_; }
  const Eigen::Matrix3d& covariance() const { return p_; }

 private:
  Eigen::Matrix3d f_, q_, p_;
  Eigen::Vector3d x_;
};

}  // namespace tiplab
