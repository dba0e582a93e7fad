#include "estimation/kalman_zmp_estimator.h"

#include <cmath>

#include "estimation/point_mass_zmp.h"

namespace tiplab {

KalmanZmpEstimator::KalmanZmpEstimator(const ExcavatorKinematics& kin,
                                       const EstimatorParams& params)
    : EstimatorBase(kin, params),
      kf_{StrokeKalman(params.sample_period, params.kalman.jerk_psd),
          StrokeKalman(params.sample_period, params.kalman.jerk_psd),
          StrokeKalman(params.sample_period, params.kalman.jerk_psd)},
      swing_(params.differentiation, params.sample_period),
      attitude_(params.kalman.attitude_time_constant, params.sample_period),
      correction_(kin_, params.load_correction.sensing, params.sample_period) {
  for (int k = 0; k < kNumCylinders; ++k) {
    max_accel_[k] = kin_.model().cylinder(static_cast<CylinderId>(k)).max_acceleration;
  }
}

std::vector<TunableParam> KalmanZmpEstimator::Tunables() {
  std::vector<TunableParam> t = {
      {"kalman.jerk_psd", {"0.01", "0.1", "1.0", "10.0", "100.0"}},
      {"kalman.length_sigma", {"1.0e-6", "1.0e-5", "1.0e-4", "1.0e-3"}},
      {"kalman.joint_accel_sigma", {"0.5", "1.0", "2.0", "4.0"}},
      {"kalman.gyro_rate_sigma", {"0.003", "0.01", "0.03"}},
      {"kalman.attitude_time_constant", {"0.3", "1.0", "3.0"}},
      DifferentiationTunable()};
  for (auto& l : LoadCorrectionTunables()) t.push_back(l);
  for (auto& w : WarningTunables()) t.push_back(w);
  return t;
}

void KalmanZmpEstimator::reset() {
  started_ = false;
  swing_.reset();
  attitude_.reset();
  rate_count_ = 0;
  correction_.reset();
  wrench_ = PlanarWrench{};
  resetBase();
}

void KalmanZmpEstimator::fuseJointAccel(int k, double qdd) {
  // qdd = g L'' + c at the predicted (L, L'): boom and arm from the cylinder triangle,
  //   q' = d1 L', q'' = d1 L'' + d2 L'^2;
  // the bucket through the rocker rho and the four-bar bucket(rho):
  //   bucket'' = b1 (d1 L'' + d2 L'^2) + b2 (d1 L')^2.
  const Eigen::Vector3d& x = kf_[k].state();
  const auto d = kin_.cylinderJoint(static_cast<CylinderId>(k)).angleAt(x[0]);
  if (!d.ok()) return;
  double g = d.value.d1, c = d.value.d2 * x[1] * x[1];
  if (k == 2) {
    const auto pose = kin_.linkage().fromRocker(d.value.angle);
    if (!pose.ok()) return;
    const double b1 = pose.value.bucket_d1, b2 = pose.value.bucket_d2;
    const double rho_d = d.value.d1 * x[1];
    c = b1 * c + b2 * rho_d * rho_d;
    g *= b1;
  }
  if (std::abs(g) < 1e-12) return;
  const double sigma = params_.kalman.joint_accel_sigma / std::abs(g);
  kf_[k].measure(2, (qdd - c) / g, sigma * sigma);
}

void KalmanZmpEstimator::fuseGyroRates(const SensorSample& sample) {
  // Side-plane angles turn about -y_S and the link frames keep y_S (docs/notation.md), so a
  // joint rate is minus the difference of the y rates of the gyros on either side of it.
  const RawImuSample* g[3] = {&sample.imus[static_cast<int>(ImuSlot::kUpper)],
                              &sample.imus[static_cast<int>(ImuSlot::kBoom)],
                              &sample.imus[static_cast<int>(ImuSlot::kArm)]};
  for (int k = 0; k < 2; ++k) {  // boom (S-B), arm (B-A)
    if (!g[k]->present || !g[k + 1]->present) continue;
    const double qd = -(g[k + 1]->angular_rate.y() - g[k]->angular_rate.y());
    const auto d = kin_.cylinderJoint(static_cast<CylinderId>(k)).angleAt(kf_[k].state()[0]);
    if (!d.ok() || std::abs(d.value.d1) < 1e-12) continue;
    // q' = d1 L'  ->  L' = q' / d1, sigma_L' = sigma_q' / |d1|.
    const double sigma = params_.kalman.gyro_rate_sigma / std::abs(d.value.d1);
    kf_[k].measure(1, qd / d.value.d1, sigma * sigma);
  }
}

bool KalmanZmpEstimator::attitude(const SensorSample& sample, ImuSample* out) {
  const RawImuSample& raw = sample.imus[static_cast<int>(ImuSlot::kUndercarriage)];
  if (sample.has_imu) {
    *out = sample.imu;
    return true;
  }
  if (raw.present) {
    *out = attitude_.step(raw);
    return true;
  }
  return false;
}

Estimate KalmanZmpEstimator::update(const SensorSample& sample) {
  const KalmanParams& kp = params_.kalman;
  const double r_len = kp.length_sigma * kp.length_sigma;
  if (!started_) {
    // At rest before the first sample: rate prior of 0.1 m/s, acceleration prior of the spec.
    for (int k = 0; k < kNumCylinders; ++k) {
      kf_[k].initialise(sample.length[k], r_len, 0.01, max_accel_[k] * max_accel_[k]);
    }
    started_ = true;
  } else {
    for (int k = 0; k < kNumCylinders; ++k) {
      kf_[k].predict();
      kf_[k].measure(0, sample.length[k], r_len);
    }
  }
  if (kp.use_accel && sample.has_stroke_accel) {
    const double r = kp.stroke_accel_sigma * kp.stroke_accel_sigma;
    for (int k = 0; k < kNumCylinders; ++k) kf_[k].measure(2, sample.stroke_accel[k], r);
  } else if (kp.use_accel && sample.has_joint_accel) {
    for (int k = 0; k < kNumCylinders; ++k) fuseJointAccel(k, sample.joint_accel[k]);
  }
  if (kp.use_gyro_rates) fuseGyroRates(sample);
  // The swing and attitude filters see every sample, so that their histories have no gaps.
  const SwingState sw = swing_.step(sample);
  ImuSample imu;
  const bool has_attitude = kp.use_imu && attitude(sample, &imu);
  CylinderState c;
  for (int k = 0; k < kNumCylinders; ++k) {
    c.length[k] = kf_[k].state()[0];
    c.rate[k] = kf_[k].state()[1];
    c.accel[k] = kf_[k].state()[2];
  }
  const auto s = kin_.jointsFromCylinders(c);
  if (!s.ok()) return invalid(sample.time);
  const Eigen::Vector3d g_U = has_attitude ? GravityInU(imu.pitch, imu.roll)
                                           : Eigen::Vector3d(0, 0, -kStandardGravity);
  mk_.setPosture(s.value, sw.angle);
  MassMotion mm;
  mk_.motion(s.value, sw.rate, sw.accel, kp.rotational_inertia, &mm);
  if (has_attitude && kp.base_rocking) addBaseRocking(imu, &mm);
  const ZmpResult z = PointMassZmp(mk_.masses(), mm, g_U);
  if (!z.ok) return invalid(sample.time);
  if (!params_.load_correction.enabled) {
    last_point_ = z.zmp;
    return finish(sample.time, z.zmp, z.force, z.com.z());
  }
  // The sensed wrench with the filtered motion (and the rocking, tilted gravity) in the
  // attachment's inverse dynamics; its sums added to the ZMP's.
  PlanarWrench w;
  if (!correction_.sense(sample, mk_, s.value, c.rate, mm, g_U, kp.rotational_inertia, &w)) {
    return invalid(sample.time);
  }
  const WrenchInU ext = ExternalWrenchInU(kin_.model(), w, sw.angle);
  ZmpSums sums = ZmpMomentSums(mk_.masses(), mm, g_U);
  sums += ext.sums;
  if (!(sums.fz > 0)) return invalid(sample.time);  // the load would lift the machine
  wrench_ = w;
  last_point_ = Eigen::Vector2d(sums.mx / sums.fz, sums.my / sums.fz);
  return finish(sample.time, last_point_, z.force + ext.force, z.com.z());
}

void KalmanZmpEstimator::addBaseRocking(const ImuSample& imu, MassMotion* mm) {
  // The whole machine turns with the base at w = (roll rate, pitch rate, 0) (small angles, in
  // U) about a point P on the ground; P is taken as the last estimate, where the ground holds
  // the machine. alpha by the one-sided second-order difference of the rates:
  //   alpha_k = (3 w_k - 4 w_{k-1} + w_{k-2}) / (2 T).
  // Each mass centre gains alpha x r + w x (w x r) + 2 w x v_rel, r = p_i - P.
  const double w_now[2] = {imu.roll_rate, imu.pitch_rate};
  Eigen::Vector3d alpha = Eigen::Vector3d::Zero();
  if (rate_count_ >= 2) {
    const double t2 = 2.0 * params_.sample_period;
    alpha.x() = (3 * w_now[0] - 4 * rate_hist_[1][0] + rate_hist_[0][0]) / t2;
    alpha.y() = (3 * w_now[1] - 4 * rate_hist_[1][1] + rate_hist_[0][1]) / t2;
  }
  for (int a = 0; a < 2; ++a) rate_hist_[0][a] = rate_hist_[1][a], rate_hist_[1][a] = w_now[a];
  rate_count_ = std::min(rate_count_ + 1, 2);
  const Eigen::Vector3d w(w_now[0], w_now[1], 0.0);
  const Eigen::Vector3d pivot(last_point_.x(), last_point_.y(), 0.0);
  for (PointMotion& b : mm->bodies) {
    const Eigen::Vector3d r = b.com - pivot;
    b.com_acc += alpha.cross(r) + w.cross(w.cross(r)) + 2.0 * w.cross(b.com_vel);
  }
}

}  // namespace tiplab
