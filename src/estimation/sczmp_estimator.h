// Static compensation ZMP (the paper's Fig. 8): the ZMP estimator's point and the CoG from the
// same kinematics, combined by SczmpCompensator with the configured error scope and low-pass.
#pragma once

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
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
                                             kParamScope | kParamFilter;
  static std::vector<TunableParam> Tunables();
  // The scope used at the last update (for plots and tests).
  const ScopeBox& lastScope() const { return scope_; }

 private:
  MotionFromSensors motion_;
  SczmpCompensator compensator_;
  Eigen::Vector3d max_accel_;
  ScopeBox scope_;
};

}  // namespace tiplab
