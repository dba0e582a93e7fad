#include "estimation/cog_estimator.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {

CogEstimator::CogEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params)
    : EstimatorBase(kin, params) {}

Estimate CogEstimator::update(const SensorSample& sample) {
  CylinderState c;
  c.length = sample.length;
  const auto joints = kin_.jointsFromCylinders(c);
  if (!joints.ok()) return invalid(sample.time);
  mk_.setPosture(joints.value, sample.swing.angle);
  const Eigen::Vector3d com_U = mk_.calcCentreOfMass();
  return finish(sample.time, com_U.head<2>(),
                total_mass_ * Eigen::Vector3d(0, 0, -kStandardGravity), com_U.z());
}

}  // namespace tiplab
