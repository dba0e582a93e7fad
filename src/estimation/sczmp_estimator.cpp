#include "estimation/sczmp_estimator.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {

SczmpEstimator::SczmpEstimator(const ExcavatorKinematics& kin, const EstimatorParams& params)
    : EstimatorBase(kin, params),
      motion_(kin_, params),
      compensator_(params.filter, params.cutoff_hz, params.sample_period),
      correction_(kin_, params.load_correction.sensing, params.sample_period) {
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
  for (auto& l : LoadCorrectionTunables()) t.push_back(l);
  for (auto& w : WarningTunables()) t.push_back(w);
  return t;
}

void SczmpEstimator::reset() {
  motion_.reset();
  compensator_.reset();
  scope_ = ScopeBox{};
  correction_.reset();
  wrench_ = PlanarWrench{};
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
  const bool corrected = params_.load_correction.enabled;
  Eigen::Vector2d cog = z.com.head<2>(), zmp = z.zmp;
  Eigen::Vector3d f_r = z.force;
  WrenchInU ext;
  if (corrected) {
    // The sensed wrench with this estimator's own motion in the attachment's inverse dynamics,
    // added to the ZMP sums and to the CoG's static sums alike.
    PlanarWrench w;
    if (!correction_.sense(sample, mk_, s, c.rate, mm, g_U, params_.rotational_inertia, &w)) {
      return invalid(sample.time);
    }
    ext = ExternalWrenchInU(kin_.model(), w, sw.angle);
    ZmpSums sums = ZmpMomentSums(mk_.masses(), mm, g_U);
    sums += ext.sums;
    const CorrectedCog cc = LoadCorrectedCog(z.com, total_mass_, g_U, ext.sums);
    if (!(sums.fz > 0) || !cc.ok) return invalid(sample.time);  // the load would lift it
    wrench_ = w;
    cog = cc.point;
    zmp = Eigen::Vector2d(sums.mx / sums.fz, sums.my / sums.fz);
    f_r += ext.force;
  }
  switch (params_.scope_mode) {
    case ScopeMode::kNone: scope_ = ScopeBox{}; break;
    case ScopeMode::kFixed: scope_ = FixedErrorScope(params_.scope_fixed); break;
    case ScopeMode::kKinematic:
      scope_ = KinematicErrorScope(mk_, s, mm, c, d1, max_accel_, params_.rotational_inertia, g_U,
                                   corrected ? &ext.sums : nullptr);
      break;
  }
  const Eigen::Vector2d p = compensator_.step(cog, zmp, scope_);
  return finish(sample.time, p, f_r, z.com.z());
}

}  // namespace tiplab
