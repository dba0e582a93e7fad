#include "estimation/zmp_estimator.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {

ZmpEstimator::ZmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params)
    : EstimatorBase(kin, params), motion_(kin_, params) {}

std::vector<TunableParam> ZmpEstimator::Tunables() {
  std::vector<TunableParam> t = {DifferentiationTunable()};
  for (auto& w : WarningTunables()) t.push_back(w);
  return t;
}

void ZmpEstimator::reset() {
  motion_.reset();
  resetBase();
}

Estimate ZmpEstimator::update(const SensorSample& sample) {
  MechanismState s;
  CylinderState c;
  SwingState sw;
  if (!motion_.update(sample, &s, &c, &sw)) return invalid(sample.time);
  mk_.setPosture(s, sw.angle);
  MassMotion mm;
  mk_.motion(s, sw.rate, sw.accel, params_.rotational_inertia, &mm);
  const ZmpResult z = PointMassZmp(mk_.masses(), mm, Eigen::Vector3d(0, 0, -kStandardGravity));
  if (!z.ok) return invalid(sample.time);
  return finish(sample.time, z.zmp, z.force, z.com.z());
}

}  // namespace tiplab
