#include "estimation/mass_kinematics.h"

#include <cmath>

namespace tiplab {
namespace {

inline Eigen::Vector2d Rot(const Eigen::Vector2d& v, double c, double s) {
  return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}
inline Eigen::Vector2d J(const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); }

// Velocity and acceleration of a point at offset r (already rotated) from an origin moving with
// (v0, a0) on a link turning with (w, al): v = v0 + w J r, a = a0 + al J r - w^2 r.
inline void Carry(const Eigen::Vector2d& r, double w, double al, const Eigen::Vector2d& v0,
                  const Eigen::Vector2d& a0, Eigen::Vector2d* v, Eigen::Vector2d* a) {
  const Eigen::Vector2d jr = J(r);
  *v = v0 + w * jr;
  *a = a0 + al * jr - (w * w) * r;
}

}  // namespace

MassKinematics::MassKinematics(const ExcavatorKinematics& kin) : masses_(kin.masses()) {
  const ExcavatorModel& m = kin.model();
  const MechanismPins& p = m.pins;
  a1_ = p.boom_foot;
  d_arm_ = p.arm_pivot - p.boom_foot;
  d_bucket_ = p.bucket_pivot - p.arm_pivot;
  d_rocker_ = p.rocker_pivot - p.arm_pivot;
  d_link_ = p.rocker_link - p.rocker_pivot;
  const Inertial* links[kNumLinks] = {&m.boom, &m.arm, &m.bucket, &m.rocker, &m.link};
  const PlanePoint origins[kNumLinks] = {p.boom_foot, p.arm_pivot, p.bucket_pivot,
                                         p.rocker_pivot, p.rocker_link};
  for (int i = 0; i < kNumLinks; ++i) {
    d_com_[i] = Eigen::Vector2d(links[i]->com.x(), links[i]->com.z()) - origins[i];
    com_y_[i] = links[i]->com.y();
    iyy_[i] = links[i]->inertia_com(1, 1);
  }
  upper_com_ = m.upper_structure.com;
  under_com_ = m.undercarriage.inertial.com;
  swing_origin_ = Eigen::Vector3d(m.swing.axis_x, 0.0, m.swing.bearing_height);
  for (double mi : masses_) total_mass_ += mi;
}

void MassKinematics::setPosture(const MechanismState& s, double swing_angle) {
  const double th_arm = s.q[0] + s.q[1];
  const double th[kNumLinks] = {s.q[0], th_arm, th_arm + s.q[2], th_arm + s.rocker,
                                th_arm + s.link};
  double c[kNumLinks], sn[kNumLinks];
  for (int i = 0; i < kNumLinks; ++i) c[i] = std::cos(th[i]), sn[i] = std::sin(th[i]);
  r_arm_ = Rot(d_arm_, c[0], sn[0]);
  r_bucket_ = Rot(d_bucket_, c[1], sn[1]);
  r_rocker_ = Rot(d_rocker_, c[1], sn[1]);
  r_link_ = Rot(d_link_, c[3], sn[3]);
  for (int i = 0; i < kNumLinks; ++i) r_com_[i] = Rot(d_com_[i], c[i], sn[i]);
  // Link origins and mass centres in S's side plane.
  const Eigen::Vector2d o_arm = a1_ + r_arm_;
  const Eigen::Vector2d o[kNumLinks] = {a1_, o_arm, o_arm + r_bucket_, o_arm + r_rocker_,
                                        o_arm + r_rocker_ + r_link_};
  c_psi_ = std::cos(swing_angle), s_psi_ = std::sin(swing_angle);
  auto rot_z = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector3d(c_psi_ * v.x() - s_psi_ * v.y(), s_psi_ * v.x() + c_psi_ * v.y(),
                           v.z());
  };
  com_U_[0] = under_com_;
  p_SoXcm_U_[0].setZero();
  p_SoXcm_U_[1] = rot_z(upper_com_);
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Vector2d com_S = o[i] + r_com_[i];
    p_SoXcm_U_[BodySlot(Link(i))] = rot_z(Eigen::Vector3d(com_S.x(), com_y_[i], com_S.y()));
  }
  for (int i = 1; i < kNumBodies; ++i) com_U_[i] = swing_origin_ + p_SoXcm_U_[i];
}

void MassKinematics::motion(const MechanismState& s, double swing_rate, double swing_accel,
                            bool rotational_inertia, MassMotion* out) const {
  // Absolute link rates and accelerations in the side plane.
  const double w_arm = s.qd[0] + s.qd[1], al_arm = s.qdd[0] + s.qdd[1];
  const double w[kNumLinks] = {s.qd[0], w_arm, w_arm + s.qd[2], w_arm + s.rocker_d,
                               w_arm + s.link_d};
  const double al[kNumLinks] = {s.qdd[0], al_arm, al_arm + s.qdd[2], al_arm + s.rocker_dd,
                                al_arm + s.link_dd};
  // Origins: boom foot fixed; arm pivot on the boom; bucket and rocker pivots on the arm; the
  // rocker-link pin on the rocker.
  Eigen::Vector2d ov[kNumLinks], oa[kNumLinks];
  ov[0].setZero();
  oa[0].setZero();
  Carry(r_arm_, w[0], al[0], ov[0], oa[0], &ov[1], &oa[1]);
  Carry(r_bucket_, w[1], al[1], ov[1], oa[1], &ov[2], &oa[2]);
  Carry(r_rocker_, w[1], al[1], ov[1], oa[1], &ov[3], &oa[3]);
  Carry(r_link_, w[3], al[3], ov[3], oa[3], &ov[4], &oa[4]);
  // Into U: v_U = R v + w_US x R p, a_U = R a + 2 w_US x R v + al_US x R p + w_US x (w_US x R p),
  // w_US = swing_rate z (R p = p_SoXcm_U, relative to the swing origin So).
  auto rot_z = [&](double x, double z) {
    return Eigen::Vector3d(c_psi_ * x, s_psi_ * x, z);
  };
  auto z_cross = [](double k, const Eigen::Vector3d& v) {
    return Eigen::Vector3d(-k * v.y(), k * v.x(), 0.0);
  };
  BodyMotions& b = out->bodies;
  b[0].com = com_U_[0];
  b[0].com_vel.setZero();
  b[0].com_acc.setZero();
  for (int i = 1; i < kNumBodies; ++i) {
    Eigen::Vector3d v_SXcm_U = Eigen::Vector3d::Zero(), a_SXcm_U = Eigen::Vector3d::Zero();
    if (i >= 2) {
      Eigen::Vector2d cv, ca;
      Carry(r_com_[i - 2], w[i - 2], al[i - 2], ov[i - 2], oa[i - 2], &cv, &ca);
      v_SXcm_U = rot_z(cv.x(), cv.y());
      a_SXcm_U = rot_z(ca.x(), ca.y());
    }
    const Eigen::Vector3d& p_SoXcm_U = p_SoXcm_U_[i];
    const Eigen::Vector3d w_cross_p = z_cross(swing_rate, p_SoXcm_U);
    b[i].com = com_U_[i];
    b[i].com_vel = v_SXcm_U + w_cross_p;
    b[i].com_acc = a_SXcm_U + 2.0 * z_cross(swing_rate, v_SXcm_U) +
                   z_cross(swing_accel, p_SoXcm_U) + z_cross(swing_rate, w_cross_p);
  }
  out->hdot_xy.setZero();
  if (rotational_inertia) {
    double h = 0;
    for (int i = 0; i < kNumLinks; ++i) h += iyy_[i] * al[i];
    out->hdot_xy = Eigen::Vector2d(h * s_psi_, -h * c_psi_);
  }
}

void MassKinematics::linkAccelerations(const MechanismState& s, double al[kNumLinks],
                                       Eigen::Vector2d oa[kNumLinks]) const {
  const double al_arm = s.qdd[0] + s.qdd[1];
  al[0] = s.qdd[0];
  al[1] = al_arm;
  al[2] = al_arm + s.qdd[2];
  al[3] = al_arm + s.rocker_dd;
  al[4] = al_arm + s.link_dd;
  oa[0].setZero();
  oa[1] = al[0] * J(r_arm_);
  oa[2] = oa[1] + al[1] * J(r_bucket_);
  oa[3] = oa[1] + al[1] * J(r_rocker_);
  oa[4] = oa[3] + al[3] * J(r_link_);
}

void MassKinematics::accelerationPart(const MechanismState& s, bool rotational_inertia,
                                      MassMotion* out) const {
  double al[kNumLinks];
  Eigen::Vector2d oa[kNumLinks];
  linkAccelerations(s, al, oa);
  BodyMotions& b = out->bodies;
  for (int i = 0; i < kNumBodies; ++i) {
    b[i].com = com_U_[i];
    b[i].com_vel.setZero();
    b[i].com_acc.setZero();
  }
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Vector2d a = oa[i] + al[i] * J(r_com_[i]);
    b[BodySlot(Link(i))].com_acc = Eigen::Vector3d(c_psi_ * a.x(), s_psi_ * a.x(), a.y());
  }
  out->hdot_xy.setZero();
  if (rotational_inertia) {
    double h = 0;
    for (int i = 0; i < kNumLinks; ++i) h += iyy_[i] * al[i];
    out->hdot_xy = Eigen::Vector2d(h * s_psi_, -h * c_psi_);
  }
}

ZmpSums MassKinematics::calcAccelerationSums(const MechanismState& s,
                                         bool rotational_inertia) const {
  double al[kNumLinks];
  Eigen::Vector2d oa[kNumLinks];
  linkAccelerations(s, al, oa);
  // Undercarriage and upper structure do not accelerate at zero rates.
  ZmpSums sums;
  for (int i = 0; i < kNumLinks; ++i) {
    const Eigen::Vector2d a = oa[i] + al[i] * J(r_com_[i]);
    const double m = masses_[BodySlot(Link(i))];
    const Eigen::Vector3d f(m * c_psi_ * a.x(), m * s_psi_ * a.x(), m * a.y());
    const Eigen::Vector3d& p = com_U_[BodySlot(Link(i))];
    sums.fz += f.z();
    sums.mx += p.x() * f.z() - p.z() * f.x();
    sums.my += p.y() * f.z() - p.z() * f.y();
  }
  if (rotational_inertia) {
    double h = 0;
    for (int i = 0; i < kNumLinks; ++i) h += iyy_[i] * al[i];
    // Hdot = h (sin psi, -cos psi): mx -= Hdot_y, my += Hdot_x.
    sums.mx += h * c_psi_;
    sums.my += h * s_psi_;
  }
  return sums;
}

Eigen::Vector3d MassKinematics::calcCentreOfMass() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumBodies; ++i) sum += masses_[i] * com_U_[i];
  return sum / total_mass_;
}

}  // namespace tiplab
