// Our own estimator (docs/estimators.md, "kalman_zmp"): one StrokeKalman per cylinder fuses the
// measured length with, when the sample has them, the measured stroke accelerations (or the
// joint accelerations, mapped to a stroke-acceleration measurement through the exact
// stroke-to-angle derivatives at the predicted state); the filtered (L, L', L'') then go
// through the exact kinematics to the ZMP (point masses plus, by default, the links' planar
// I alpha term), with gravity tilted by the undercarriage IMU when kalman.use_imu is set.
// With `load_correction` (docs/estimators.md, "Load correction") the ZMP sums gain the wrench
// sensed from the cylinder pressures, its inverse dynamics taken with the filtered motion.
#pragma once

#include <array>

#include "estimation/attitude_filter.h"
#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
#include "estimation/load_correction.h"
#include "estimation/stroke_kalman.h"
#include "estimation/swing_from_sensors.h"

namespace tiplab {

class KalmanZmpEstimator final : public EstimatorBase {
 public:
  KalmanZmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params);
  Estimate update(const SensorSample& sample) override;
  void reset() override;
  const char* name() const override { return "kalman_zmp"; }
  // differentiation: the swing encoder's (realistic sensors).
  static constexpr unsigned kParamSections =
      kParamWarning | kParamKalman | kParamDifferentiation | kParamLoadCorrection;
  static std::vector<TunableParam> Tunables();
  const StrokeKalman& filter(int cylinder) const { return kf_[cylinder]; }
  // The sensed wrench of the last valid update with load_correction (S's side plane).
  const PlanarWrench& lastWrench() const { return wrench_; }

 private:
  void addBaseRocking(const ImuSample& imu, MassMotion* mm);
  // Fuses a measured joint acceleration of joint k as a stroke-acceleration measurement.
  void fuseJointAccel(int k, double qdd);
  // Fuses the boom and arm joint rates from the link gyros as stroke-rate measurements.
  void fuseGyroRates(const SensorSample& sample);
  // The base attitude for use_imu: the sample's (paper set) or the filtered raw U IMU's;
  // false when neither is present.
  bool attitude(const SensorSample& sample, ImuSample* out);

  std::array<StrokeKalman, kNumCylinders> kf_;
  Eigen::Vector3d max_accel_;
  SwingFromSensors swing_;
  AttitudeFilter attitude_;
  bool started_ = false;
  // IMU roll and pitch rates of the last two samples (base_rocking), and how many are valid.
  double rate_hist_[2][2] = {{0, 0}, {0, 0}};
  int rate_count_ = 0;
  Eigen::Vector2d last_point_ = Eigen::Vector2d::Zero();
  LoadCorrection correction_;
  PlanarWrench wrench_;
};

}  // namespace tiplab
