#include "estimation/load_sensing_estimator.h"

#include "estimation/point_mass_zmp.h"

namespace tiplab {
namespace {

BiquadCoefficients Coefficients(const EstimatorParams& p) {
  const LoadSensingParams& l = p.load_sensing;
  if (!l.filter_enabled || l.filter != FilterType::kButterworth2) return BiquadCoefficients{};
  return DesignButterworthLowPass2(l.cutoff_hz, 1.0 / p.sample_period);
}

}  // namespace

LoadSensingEstimator::LoadSensingEstimator(const ExcavatorKinematics& kin,
                                           const EstimatorParams& params)
    : EstimatorBase(kin, params),
      motion_(kin_, params),
      load_(kin_),
      biquad_{Biquad(Coefficients(params)), Biquad(Coefficients(params)),
              Biquad(Coefficients(params))},
      first_order_{FirstOrderLowPass(params.load_sensing.cutoff_hz, 1.0 / params.sample_period),
                   FirstOrderLowPass(params.load_sensing.cutoff_hz, 1.0 / params.sample_period),
                   FirstOrderLowPass(params.load_sensing.cutoff_hz, 1.0 / params.sample_period)} {
  for (int k = 0; k < kNumCylinders; ++k) {
    const CylinderParams& c = kin_.model().cylinders[k];
    area_cap_[k] = c.area_cap();
    area_rod_[k] = c.area_rod();
    if (params.load_sensing.friction_model) {
      friction_[k] = SealFrictionModel{c.friction_coulomb, c.friction_viscous, c.friction_velocity};
    }
  }
}

std::vector<TunableParam> LoadSensingEstimator::Tunables() {
  std::vector<TunableParam> t = {
      {"load_sensing.cutoff_hz", {"0.5", "1.0", "2.0", "5.0", "10.0"}},
      {"load_sensing.filter", {"none", "first_order", "butterworth2"}},
      {"load_sensing.load", {"general", "vertical"}},
      {"load_sensing.dynamics", {"motion", "static"}},
      {"load_sensing.friction", {"model", "none"}},
      DifferentiationTunable()};
  for (auto& w : WarningTunables()) t.push_back(w);
  return t;
}

void LoadSensingEstimator::reset() {
  motion_.reset();
  started_ = false;
  wrench_ = PlanarWrench{};
  resetBase();
}

PlanarWrench LoadSensingEstimator::filtered(const PlanarWrench& w, const Eigen::Vector2d& c4) {
  const LoadSensingParams& l = params_.load_sensing;
  if (!l.filter_enabled) return w;
  // Moment about C4: m_C4 = m0 - C4 x F.
  const double x[3] = {w.fx, w.fz, w.m0 - (c4.x() * w.fz - c4.y() * w.fx)};
  double y[3];
  for (int i = 0; i < 3; ++i) {
    if (l.filter == FilterType::kButterworth2) {
      if (!started_) biquad_[i].reset(x[i]);  // the load was there before the first sample
      y[i] = biquad_[i].step(x[i]);
    } else {
      if (!started_) first_order_[i].reset(x[i]);
      y[i] = first_order_[i].step(x[i]);
    }
  }
  return PlanarWrench{y[0], y[1], y[2] + (c4.x() * y[1] - c4.y() * y[0])};
}

Estimate LoadSensingEstimator::update(const SensorSample& sample) {
  const LoadSensingParams& l = params_.load_sensing;
  MechanismState s;
  CylinderState c;
  SwingState sw;
  if (!motion_.update(sample, &s, &c, &sw)) return invalid(sample.time);
  if (!sample.has_pressures) return invalid(sample.time);
  if (!l.dynamics) {
    // Static: no differentiated motion anywhere (the pressures see the attachment's dynamics).
    s.qd.setZero();
    s.qdd.setZero();
    s.rocker_d = s.rocker_dd = s.link_d = s.link_dd = 0;
    sw.rate = sw.accel = 0;
  }
  const Eigen::Vector3d g_U(0, 0, -kStandardGravity);
  mk_.setPosture(s, sw.angle);
  MassMotion mm;
  mk_.motion(s, sw.rate, sw.accel, params_.rotational_inertia, &mm);
  Eigen::Vector3d force;
  for (int k = 0; k < kNumCylinders; ++k) {
    force[k] = CylinderForceFromPressures(sample.pressure_cap[k], sample.pressure_rod[k],
                                          area_cap_[k], area_rod_[k], friction_[k], c.rate[k]);
  }
  const Eigen::Vector3d q_ext =
      load_.modelGeneralizedForces(mk_, s, mm, g_U, params_.rotational_inertia) -
      load_.cylinderGeneralizedForces(s, force);
  PlanarWrench w;
  if (!load_.solve(s, q_ext, l.load, l.min_sine, &w)) return invalid(sample.time);
  Eigen::Vector2d piv[3];
  load_.pivots(s, piv);
  w = filtered(w, piv[2]);
  started_ = true;
  ZmpSums sums = ZmpMomentSums(mk_.masses(), mm, g_U);
  const WrenchInU ext = ExternalWrenchInU(kin_.model(), w, sw.angle);
  sums += ext.sums;
  if (!(sums.fz > 0)) return invalid(sample.time);  // the load would lift the machine
  wrench_ = w;
  Eigen::Vector3d f_r = ext.force;
  for (int i = 0; i < kNumBodies; ++i) f_r += mk_.masses()[i] * (g_U - mm.bodies[i].com_acc);
  return finish(sample.time, Eigen::Vector2d(sums.mx / sums.fz, sums.my / sums.fz), f_r,
                mk_.centreOfMass().z());
}

}  // namespace tiplab
