#include "estimation/sczmp_estimator.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {

SczmpEstimator::SczmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params)
    : EstimatorBase(kin, params),
      motion_(kin_, params),
      compensator_(params.filter, params.cutoff_hz, params.sample_period) {
  for (int k = 0; k < kNumCylinders; ++k) {
    max_accel_[k] = kin_.model().cylinder(static_cast<CylinderId>(k)).max_acceleration;
  }
  reset();
}

std::vector<TunableParam> SczmpEstimator::Tunables() {
  std::vector<TunableParam> t = {
      {"filter.cutoff_hz", {"2.0", "5.0", "10.0", "15.0", "20.0", "30.0"}},
      {"scope.mode", {"none", "fixed", "kinematic"}},
      DifferentiationTunable()};
  for (auto& w : WarningTunables()) t.push_back(w);
  return t;
}

void SczmpEstimator::reset() {
  motion_.reset();
  compensator_.reset();
  scope_ = ScopeBox{};
  resetBase();
}

Estimate SczmpEstimator::update(const SensorSample& sample) {
  MechanismState s;
  CylinderState c;
  Eigen::Vector3d d1;  // dq/dL, for the kinematic scope
  SwingState sw;
  const bool kinematic = params_.scope_mode == ScopeMode::kKinematic;
  if (!motion_.update(sample, &s, &c, &sw, kinematic ? &d1 : nullptr)) return invalid(sample.time);
  const Eigen::Vector3d g_U(0, 0, -kStandardGravity);
  mk_.setPosture(s, sw.angle);
  MassMotion mm;
  mk_.motion(s, sw.rate, sw.accel, params_.rotational_inertia, &mm);
  const ZmpResult z = PointMassZmp(mk_.masses(), mm, g_U);
  if (!z.ok) return invalid(sample.time);
  switch (params_.scope_mode) {
    case ScopeMode::kNone: scope_ = ScopeBox{}; break;
    case ScopeMode::kFixed: scope_ = FixedErrorScope(params_.scope_fixed); break;
    case ScopeMode::kKinematic:
      scope_ = KinematicErrorScope(mk_, s, mm, c, d1, max_accel_, params_.rotational_inertia, g_U);
      break;
  }
  const Eigen::Vector2d p = compensator_.step(z.com.head<2>(), z.zmp, scope_);
  return finish(sample.time, p, z.force, z.com.z());
}

}  // namespace tiplab
