// Static estimator (the paper's eq. 13): measured lengths -> joint angles -> mass centres of all
// bodies -> mass-weighted mean, projected vertically onto the ground plane of U. No dynamics.
#pragma once

#include "estimation/estimator_base.h"
#include "estimation/estimator_factory.h"

namespace tiplab {

class CogEstimator final : public EstimatorBase {
 public:
  CogEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params);
  Estimate update(const SensorSample& sample) override;
  void reset() override { resetBase(); }
  const char* name() const override { return "cog"; }
  static constexpr unsigned kParamSections = kParamWarning;
  static std::vector<TunableParam> Tunables() { return WarningTunables(); }
};

}  // namespace tiplab
