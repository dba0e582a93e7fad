// Shared parts of the estimators: the estimator's own kinematics (a copy: its model may differ
// from the truth's), the support rectangle, and turning a ground point into an Estimate.
#pragma once

#include "estimation/estimator.h"
#include "estimation/estimator_params.h"
#include "estimation/mass_kinematics.h"
#include "estimation/stability_measures.h"
#include "estimation/warning_logic.h"

namespace tiplab {

class EstimatorBase : public Estimator {
 public:
  EstimatorBase(const EstimatorBase&) = delete;  // members refer to kin_
  EstimatorBase& operator=(const EstimatorBase&) = delete;

 protected:
  EstimatorBase(const ExcavatorKinematics& kin, const EstimatorParams& params);

  // A valid estimate at `point` (U [m]) with net force f_r (U [N]) and centre-of-mass height
  // (U [m]) for the FASM; remembered as the last valid one.
  Estimate finish(double time, const Eigen::Vector2d& point, const Eigen::Vector3d& f_r,
                  double com_height);
  // The last valid estimate, marked invalid, at this time.
  Estimate invalid(double time);
  void resetBase();

  const ExcavatorKinematics kin_;
  MassKinematics mk_;  // fast mass-centre kinematics of kin_'s model (posture cache)
  const EstimatorParams params_;
  const SupportRectangle support_;
  const double total_mass_;

 private:
  double fasm_at_rest_ = 1;
  Estimate last_;
  WarningLogic warning_;  // threshold, hysteresis, debounce (warning_logic.h)
};

}  // namespace tiplab
