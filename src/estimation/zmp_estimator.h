// Zero-moment-point estimator (the paper's eqs. 17-18, point masses, fixed level base, no
// external force; point_mass_zmp.h): lengths -> joints with rates and accelerations
// (motion_from_sensors.h) -> mass-centre accelerations in U -> ZMP on the ground plane of U.
#pragma once

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"
#include "estimation/motion_from_sensors.h"

namespace tiplab {

class ZmpEstimator final : public EstimatorBase {
 public:
  ZmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params);
  Estimate update(const SensorSample& sample) override;
  void reset() override;
  const char* name() const override { return "zmp"; }
  static constexpr unsigned kParamSections = kParamWarning | kParamAccelSource |
                                             kParamDifferentiation | kParamRotationalInertia;
  static std::vector<TunableParam> Tunables();

 private:
  MotionFromSensors motion_;
};

}  // namespace tiplab
