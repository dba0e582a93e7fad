#include "estimation/error_scope.h"

#include <algorithm>

#include "estimation/point_mass_zmp.h"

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

ScopeBox KinematicErrorScope(const ExcavatorKinematics& kin, const CylinderState& cyl,
                             const SwingState& swing, const Eigen::Vector3d& max_accel,
                             bool rotational_inertia, const Eigen::Vector3d& g_U) {
  ScopeBox box;
  // Velocity terms: the motion with zero stroke accelerations.
  CylinderState c0 = cyl;
  c0.accel.setZero();
  const auto s0 = kin.jointsFromCylinders(c0);
  if (!s0.ok()) return box;
  const MassMotion base = ComputeMassMotion(kin, s0.value, swing, rotational_inertia);

  // Sensitivities: the motion at rest in this posture for a unit stroke acceleration of one
  // cylinder (then a = J q'' exactly). dq/dL from the cylinder triangle; the bucket cylinder
  // drives the rocker, which drives bucket and link through the four-bar's transmission.
  MechanismState rest = s0.value;
  rest.qd.setZero();
  rest.qdd.setZero();
  rest.rocker_d = rest.rocker_dd = rest.link_d = rest.link_dd = 0;
  const SwingState still{swing.angle, 0.0, 0.0};
  std::array<MassMotion, kNumCylinders> sens;
  for (int k = 0; k < kNumCylinders; ++k) {
    const auto d = kin.cylinderJoint(static_cast<CylinderId>(k)).angleAt(cyl.length[k]);
    if (!d.ok()) return box;
    MechanismState u = rest;
    if (k < 2) {
      u.qdd[k] = d.value.d1;
    } else {
      u.rocker_dd = d.value.d1;
      u.qdd[2] = u.rocker_dd / rest.rocker_per_bucket;
      u.link_dd = rest.link_per_bucket * u.qdd[2];
    }
    sens[k] = ComputeMassMotion(kin, u, still, rotational_inertia);
  }

  // F_diff at the 8 corners of the acceleration box.
  box.lo = Eigen::Vector2d::Constant(HUGE_VAL);
  box.hi = Eigen::Vector2d::Constant(-HUGE_VAL);
  MassMotion corner = base;
  for (int mask = 0; mask < 8; ++mask) {
    double sign[kNumCylinders];
    for (int k = 0; k < kNumCylinders; ++k) sign[k] = (mask >> k) & 1 ? 1.0 : -1.0;
    for (int i = 0; i < kNumBodies; ++i) {
      Eigen::Vector3d a = base.bodies[i].a;
      for (int k = 0; k < kNumCylinders; ++k) a += sign[k] * max_accel[k] * sens[k].bodies[i].a;
      corner.bodies[i].a = a;
    }
    corner.hdot_xy = base.hdot_xy;
    for (int k = 0; k < kNumCylinders; ++k) {
      corner.hdot_xy += sign[k] * max_accel[k] * sens[k].hdot_xy;
    }
    const ZmpResult z = PointMassZmp(kin.masses(), corner, g_U);
    if (!z.ok) return ScopeBox{};
    const Eigen::Vector2d f_diff = z.zmp - z.com.head<2>();
    box.lo = box.lo.cwiseMin(f_diff);
    box.hi = box.hi.cwiseMax(f_diff);
  }
  box.bounded = true;
  return box;
}

}  // namespace tiplab
