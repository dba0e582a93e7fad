// Sensor sample -> mechanism state (joint angles, rates, accelerations) for the ZMP-type
// estimators. Rates come from differentiating the sampled lengths; accelerations either from the
// second derivative of the lengths, or from the measured stroke or joint accelerations mapped
// through the exact stroke-to-angle derivatives (ExcavatorKinematics::jointsFromCylinders /
// completeLinkage).
#pragma once

#include <array>

#include "estimation/differentiator.h"
#include "estimation/estimator_params.h"
#include "estimation/sensor_sample.h"
#include "estimation/swing_from_sensors.h"

namespace tiplab {

class MotionFromSensors {
 public:
  MotionFromSensors(const ExcavatorKinematics& kin, const EstimatorParams& p);

  // False when the lengths are out of the mechanism's range or the configured acceleration
  // source is missing from the sample; *s is then unchanged. *cyl receives lengths, rates and the
  // stroke accelerations consistent with *s (also when joint accelerations were given).
  // With d1 non-null also dq/dL per cylinder (StrokeToAngleRates) at the new state.
  // *swing receives the swing state (measured rates, or the encoder angle differentiated).
  bool update(const SensorSample& sample, MechanismState* s, CylinderState* cyl,
              SwingState* swing, Eigen::Vector3d* d1 = nullptr);
  void reset();

 private:
  const ExcavatorKinematics& kin_;
  AccelSource source_;
  std::array<Differentiator, kNumCylinders> diff_;
  SwingFromSensors swing_;
};

}  // namespace tiplab
