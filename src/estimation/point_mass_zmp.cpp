#include "estimation/point_mass_zmp.h"

#include <cmath>

namespace tiplab {

MassMotion CalcMassMotion(const ExcavatorKinematics& kin, const MechanismState& s,
                          const SwingState& swing, bool rotational_inertia) {
  MassMotion out;
  out.bodies = kin.calcBodyMotions(s, swing);
  if (rotational_inertia) {
    const ExcavatorModel& m = kin.model();
    const double iyy[kNumLinks] = {m.boom.inertia_com(1, 1), m.arm.inertia_com(1, 1),
                                   m.bucket.inertia_com(1, 1), m.rocker.inertia_com(1, 1),
                                   m.link.inertia_com(1, 1)};
    const auto links = kin.calcLinkMotions(s);
    double h = 0;  // sum I alpha about -y of S
    for (int i = 0; i < kNumLinks; ++i) h += iyy[i] * links[i].alpha;
    out.hdot_xy = Eigen::Vector2d(h * std::sin(swing.angle), -h * std::cos(swing.angle));
  }
  return out;
}

ZmpResult PointMassZmp(const std::array<double, kNumBodies>& masses, const MassMotion& motion,
                       const Eigen::Vector3d& g_U) {
  ZmpResult r;
  double fz = 0, mx = 0, my = 0, mass = 0;
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), mp = Eigen::Vector3d::Zero();
  for (int i = 0; i < kNumBodies; ++i) {
    const PointMotion& b = motion.bodies[i];
    const Eigen::Vector3d fi = masses[i] * (b.com_acc - g_U);
    fz += fi.z();
    mx += b.com.x() * fi.z() - b.com.z() * fi.x();
    my += b.com.y() * fi.z() - b.com.z() * fi.y();
    f -= fi;
    mp += masses[i] * b.com;
    mass += masses[i];
  }
  r.force = f;
  r.com = mp / mass;
  r.ok = fz > 0;
  if (r.ok) r.zmp = Eigen::Vector2d((mx - motion.hdot_xy.y()) / fz, (my + motion.hdot_xy.x()) / fz);
  return r;
}

ZmpSums ZmpMomentSums(const std::array<double, kNumBodies>& masses, const MassMotion& motion,
                      const Eigen::Vector3d& g_U) {
  ZmpSums r;
  for (int i = 0; i < kNumBodies; ++i) {
    const PointMotion& b = motion.bodies[i];
    const Eigen::Vector3d fi = masses[i] * (b.com_acc - g_U);
    r.fz += fi.z();
    r.mx += b.com.x() * fi.z() - b.com.z() * fi.x();
    r.my += b.com.y() * fi.z() - b.com.z() * fi.y();
  }
  r.mx -= motion.hdot_xy.y();
  r.my += motion.hdot_xy.x();
  return r;
}

Eigen::Vector3d GravityInU(double pitch, double roll) {
  // g_U = Rx(roll)^T Ry(pitch)^T (0, 0, -g).
  const double g = kStandardGravity;
  const double cp = std::cos(pitch), sp = std::sin(pitch), cr = std::cos(roll),
               sr = std::sin(roll);
  return Eigen::Vector3d(g * sp, -g * cp * sr, -g * cp * cr);
}

}  // namespace tiplab
