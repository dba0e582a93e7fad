// Static compensation ZMP (the paper's Fig. 8): the ZMP estimator's point and the CoG from the
// same kinematics, combined by SczmpCompensator with the configured error scope and low-pass.
// With `load_correction` (ours; docs/estimators.md, "Load correction") both the CoG and the ZMP
// sums gain the wrench sensed from the cylinder pressures (load_correction.h), and the scope
// bounds the corrected F_diff: the sensed load is a static offset outside the low-pass, the
// clamp and filter act on the dynamic part as before.
#pragma once

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
#include "estimation/load_correction.h"
#include "estimation/motion_from_sensors.h"
#include "estimation/sczmp_compensator.h"

namespace tiplab {

class SczmpEstimator final : public EstimatorBase {
 public:
  SczmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params);
  Estimate update(const SensorSample& sample) override;
  void reset() override;
  const char* name() const override { return "sczmp"; }
  static constexpr unsigned kParamSections = kParamWarning | kParamAccelSource |
                                             kParamDifferentiation | kParamRotationalInertia |
                                             kParamScope | kParamFilter | kParamLoadCorrection;
  static std::vector<TunableParam> Tunables();
  // The scope used at the last update (for plots and tests).
  const ScopeBox& lastScope() const { return scope_; }
  // The sensed wrench of the last valid update with load_correction (S's side plane).
  const PlanarWrench& lastWrench() const { return wrench_; }

 private:
  MotionFromSensors motion_;
  SczmpCompensator compensator_;
  Eigen::Vector3d max_accel_;
  ScopeBox scope_;
  LoadCorrection correction_;
  PlanarWrench wrench_;
};

}  // namespace tiplab
