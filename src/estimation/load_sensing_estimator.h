// Load-sensing ZMP (ours; docs/estimators.md, "Load sensing"): the cylinder forces from the cap
// and rod pressures (minus the assumed seal friction), the external wrench on the bucket that
// balances the attachment's generalized forces (load_wrench.h), optionally low-passed, added to
// the ZMP sums of the estimator's model, so that a payload or any force on the bucket the
// kinematics cannot see moves the estimate. `load_sensing.dynamics: static` uses no
// accelerations at all (the pressures carry the attachment's dynamics).
#pragma once

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
#include "estimation/load_correction.h"
#include "estimation/motion_from_sensors.h"

namespace tiplab {

class LoadSensingEstimator final : public EstimatorBase {
 public:
  LoadSensingEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params);
  Estimate update(const SensorSample& sample) override;
  void reset() override;
  const char* name() const override { return "load_sensing"; }
  static constexpr unsigned kParamSections = kParamWarning | kParamAccelSource |
                                             kParamDifferentiation | kParamRotationalInertia |
                                             kParamLoadSensing;
  static std::vector<TunableParam> Tunables();
  // The (filtered) external wrench of the last valid update, S's side plane.
  const PlanarWrench& lastWrench() const { return wrench_; }

 private:
  MotionFromSensors motion_;
  LoadCorrection sensing_;  // pressures -> the (filtered) external wrench
  PlanarWrench wrench_;
};

}  // namespace tiplab
