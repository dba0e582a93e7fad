#include "estimation/error_scope.h"

#include <algorithm>
#include <cmath>

#include "estimation/point_mass_zmp.h"
#include "estimation/stroke_jacobian.h"

namespace tiplab {

Eigen::Vector2d ScopeBox::clamp(const Eigen::Vector2d& v) const {
  if (!bounded) return v;
  return Eigen::Vector2d(std::clamp(v.x(), lo.x(), hi.x()), std::clamp(v.y(), lo.y(), hi.y()));
}

ScopeBox FixedErrorScope(double half_width) {
  ScopeBox b;
  b.bounded = true;
  b.lo = Eigen::Vector2d::Constant(-half_width);
  b.hi = Eigen::Vector2d::Constant(half_width);
  return b;
}

ScopeBox KinematicErrorScope(const MassKinematics& mk, const MechanismState& s,
                             const MassMotion& motion, const CylinderState& cyl,
                             const Eigen::Vector3d& d1, const Eigen::Vector3d& max_accel,
                             bool rotational_inertia, const Eigen::Vector3d& g_U,
                             const ZmpSums* external) {
  // Sensitivities S_k: the motion at rest in this posture for a unit stroke acceleration of one
  // cylinder (then a = J q'' exactly). dq/dL from the cylinder triangle; the bucket cylinder
  // drives the rocker, which drives bucket and link through the four-bar's transmission.
  MechanismState rest = s;
  rest.qd.setZero();
  rest.qdd.setZero();
  rest.rocker_d = rest.rocker_dd = rest.link_d = rest.link_dd = 0;
  std::array<ZmpSums, kNumCylinders> sens;  // linear parts of the ZMP sums per unit L''_k
  for (int k = 0; k < kNumCylinders; ++k) {
    MechanismState u = rest;
    if (k < 2) {
      u.qdd[k] = d1[k];
    } else {
      u.rocker_dd = d1[k];
      u.qdd[2] = u.rocker_dd / rest.rocker_per_bucket;
      u.link_dd = rest.link_per_bucket * u.qdd[2];
    }
    sens[k] = mk.calcAccelerationSums(u, rotational_inertia);
  }
  // Velocity, swing and gravity terms: the sums with zero stroke accelerations.
  ZmpSums base = ZmpMomentSums(mk.masses(), motion, g_U);
  for (int k = 0; k < kNumCylinders; ++k) base += sens[k].scaled(-cyl.accel[k]);
  Eigen::Vector2d com_U = mk.calcCentreOfMass().head<2>();
  if (external) {
    base += *external;
    double total_mass = 0;
    for (double m : mk.masses()) total_mass += m;
    const CorrectedCog cog = LoadCorrectedCog(mk.calcCentreOfMass(), total_mass, g_U, *external);
    if (!cog.ok) return ScopeBox{};
    com_U = cog.point;
  }

  // F_diff = (mx / fz, my / fz) - CoG at the 8 corners of the acceleration box.
  ScopeBox box;
  box.lo = Eigen::Vector2d::Constant(HUGE_VAL);
  box.hi = Eigen::Vector2d::Constant(-HUGE_VAL);
  for (int mask = 0; mask < 8; ++mask) {
    ZmpSums corner = base;
    for (int k = 0; k < kNumCylinders; ++k) {
      corner += sens[k].scaled(((mask >> k) & 1 ? 1.0 : -1.0) * max_accel[k]);
    }
    if (!(corner.fz > 0)) return ScopeBox{};
    const Eigen::Vector2d f_diff(corner.mx / corner.fz - com_U.x(),
                                 corner.my / corner.fz - com_U.y());
    box.lo = box.lo.cwiseMin(f_diff);
    box.hi = box.hi.cwiseMax(f_diff);
  }
  box.bounded = true;
  return box;
}

CorrectedCog LoadCorrectedCog(const Eigen::Vector3d& com, double mass, const Eigen::Vector3d& g_U,
                              const ZmpSums& external) {
  const double fz0 = -g_U.z() * mass;
  const double fz = fz0 + external.fz;
  CorrectedCog c;
  if (!(fz > 0)) return c;
  c.ok = true;
  c.point = Eigen::Vector2d((fz0 * com.x() + external.mx) / fz, (fz0 * com.y() + external.my) / fz);
  return c;
}

ScopeBox KinematicErrorScope(const ExcavatorKinematics& kin, const CylinderState& cyl,
                             const SwingState& swing, const Eigen::Vector3d& max_accel,
                             bool rotational_inertia, const Eigen::Vector3d& g_U) {
  const auto s = kin.jointsFromCylinders(cyl);
  if (!s.ok()) return ScopeBox{};
  MassKinematics mk(kin);
  mk.setPosture(s.value, swing.angle);
  MassMotion motion;
  mk.motion(s.value, swing.rate, swing.accel, rotational_inertia, &motion);
  return KinematicErrorScope(mk, s.value, motion, cyl, StrokeToAngleRates(kin, s.value, cyl.length),
                             max_accel, rotational_inertia, g_U);
}

}  // namespace tiplab
