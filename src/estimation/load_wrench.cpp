#include "estimation/load_wrench.h"

#include <cmath>

namespace tiplab {

double SealFrictionModel::at(double v) const {
  return coulomb * std::tanh(v / velocity) + viscous * v;
}

double CylinderForceFromPressures(double p_cap, double p_rod, double area_cap, double area_rod,
                                  const SealFrictionModel& friction, double rate) {
  return p_cap * area_cap - p_rod * area_rod - friction.at(rate);
}

AttachmentLoad::AttachmentLoad(const ExcavatorKinematics& kin) : kin_(kin) {
  const ExcavatorModel& m = kin.model();
  a1_ = m.pins.boom_foot;
  d_b3_ = m.pins.arm_pivot - m.pins.boom_foot;
  d_c4_ = m.pins.bucket_pivot - m.pins.arm_pivot;
  const Inertial* links[kNumLinks] = {&m.boom, &m.arm, &m.bucket, &m.rocker, &m.link};
  for (int i = 0; i < kNumLinks; ++i) iyy_[i] = links[i]->inertia_com(1, 1);
  for (int k = 0; k < kNumCylinders; ++k) {
    const CylinderParams& c = m.cylinders[k];
    area_norm_[k] = std::hypot(c.area_cap(), c.area_rod());
  }
}

void AttachmentLoad::pivots(const MechanismState& s, Eigen::Vector2d p[3]) const {
  p[0] = a1_;
  p[1] = a1_ + Rotate(d_b3_, s.q[0]);
  p[2] = p[1] + Rotate(d_c4_, s.q[0] + s.q[1]);
}

Eigen::Vector3d AttachmentLoad::lengthPerAngle(const MechanismState& s) const {
  const double angle[kNumCylinders] = {s.q[0], s.q[1], s.rocker};
  Eigen::Vector3d dl;
  for (int k = 0; k < kNumCylinders; ++k) {
    dl[k] = kin_.cylinderJoint(static_cast<CylinderId>(k)).lengthAt(angle[k]).d1;
  }
  dl[2] *= s.rocker_per_bucket;  // L depends on the bucket angle through the rocker
  return dl;
}

Eigen::Vector3d AttachmentLoad::cylinderGeneralizedForces(const MechanismState& s,
                                                          const Eigen::Vector3d& force) const {
  return force.cwiseProduct(lengthPerAngle(s));
}

Eigen::Vector3d AttachmentLoad::modelGeneralizedForces(const MassKinematics& mk,
                                                       const MechanismState& s,
                                                       const MassMotion& mm,
                                                       const Eigen::Vector3d& g_U,
                                                       bool rotational_inertia) const {
  // Absolute angular accelerations of the links (counter-clockwise in the side plane) and the
  // rate of each link's angle per unit rate of joint k (the linkage through its transmission).
  const double al_arm = s.qdd[0] + s.qdd[1];
  const double alpha[kNumLinks] = {s.qdd[0], al_arm, al_arm + s.qdd[2], al_arm + s.rocker_dd,
                                   al_arm + s.link_dd};
  const double dtheta[kNumLinks][3] = {{1, 0, 0}, {1, 1, 0}, {1, 1, 1},
                                       {1, 1, s.rocker_per_bucket}, {1, 1, s.link_per_bucket}};
  const auto& masses = mk.masses();
  Eigen::Vector3d q = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k) {
    // At zero rates the mass-centre accelerations for a unit acceleration of joint k are the
    // columns dp_i/dq_k of the Jacobian (in U, swing included).
    MechanismState unit = s;
    unit.qdd.setZero();
    unit.qdd[k] = 1.0;
    unit.rocker_dd = k == 2 ? s.rocker_per_bucket : 0.0;
    unit.link_dd = k == 2 ? s.link_per_bucket : 0.0;
    MassMotion col;
    mk.accelerationPart(unit, false, &col);
    for (int i = 0; i < kNumLinks; ++i) {
      const int b = BodySlot(static_cast<Link>(i));
      q[k] += masses[b] * col.bodies[b].com_acc.dot(mm.bodies[b].com_acc - g_U);
      if (rotational_inertia) q[k] += iyy_[i] * alpha[i] * dtheta[i][k];
    }
  }
  return q;
}

bool AttachmentLoad::solve(const MechanismState& s, const Eigen::Vector3d& q_ext, ExternalLoad model,
                           double min_sine, PlanarWrench* out) const {
  Eigen::Vector2d p[3];
  pivots(s, p);
  const Eigen::Vector2d boom = p[1] - p[0], arm = p[2] - p[1];
  const double det = Cross(boom, arm);
  if (model == ExternalLoad::kGeneral && std::abs(det) >= min_sine * boom.norm() * arm.norm()) {
    // Rows j - (j+1) eliminate m0: (z_j - z_{j+1}) fx - (x_j - x_{j+1}) fz = Q_j - Q_{j+1}.
    //   [-boom.z  boom.x] [fx]   [Q_A - Q_B]
    //   [-arm.z   arm.x ] [fz] = [Q_B - Q_C]     determinant = boom x arm.
    const double r1 = q_ext[0] - q_ext[1], r2 = q_ext[1] - q_ext[2];
    out->fx = (arm.x() * r1 - boom.x() * r2) / det;
    out->fz = (arm.y() * r1 - boom.y() * r2) / det;
    out->m0 = q_ext[0] - p[0].y() * out->fx + p[0].x() * out->fz;
    return true;
  }
  // Vertical force: rows (-x_j) fz + m0 = Q_j, weighted by 1 / sigma(Q_j).
  const Eigen::Vector3d dl = lengthPerAngle(s);
  double sxx = 0, sx = 0, s1 = 0, sxq = 0, sq = 0;
  for (int j = 0; j < 3; ++j) {
    const double sigma = std::abs(dl[j]) * area_norm_[j];
    if (!(sigma > 0)) return false;
    const double w = 1.0 / (sigma * sigma), x = p[j].x();
    sxx += w * x * x, sx += w * x, s1 += w, sxq += w * x * q_ext[j], sq += w * q_ext[j];
  }
  // Normal equations [sxx -sx; -sx s1] [fz; m0] = [-sxq; sq].
  const double d = sxx * s1 - sx * sx;
  if (!(std::abs(d) > 1e-12 * sxx * s1)) return false;  // all pivots above each other
  out->fx = 0;
  out->fz = (-sxq * s1 + sx * sq) / d;
  out->m0 = (sxx * sq - sx * sxq) / d;
  return true;
}

WrenchInU ExternalWrenchInU(const ExcavatorModel& model, const PlanarWrench& w,
                            double swing_angle) {
  const double c = std::cos(swing_angle), s = std::sin(swing_angle), y = model.mechanism_y;
  const Eigen::Vector3d f(c * w.fx, s * w.fx, w.fz);
  const Eigen::Vector3d m_S(y * w.fz, -w.m0, -y * w.fx);
  const Eigen::Vector3d p_UoSo_U(model.swing.axis_x, 0.0, model.swing.bearing_height);
  const Eigen::Vector3d m_U = Eigen::Vector3d(c * m_S.x() - s * m_S.y(), s * m_S.x() + c * m_S.y(),
                                              m_S.z()) +
                              p_UoSo_U.cross(f);
  WrenchInU out;
  out.force = f;
  out.sums.fz = -f.z();
  out.sums.mx = m_U.y();
  out.sums.my = -m_U.x();
  return out;
}

}  // namespace tiplab
