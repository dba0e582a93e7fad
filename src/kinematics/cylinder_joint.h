// A hydraulic cylinder acting across a revolute joint: the triangle pivot - base pin - rod pin
// (the paper's eqs. 3-6, for any pin table). The base pin is fixed on the parent body, the rod
// pin on the child; q is the child's rotation about the pivot relative to the reference pose,
// counter-clockwise in the side plane (x forward, z up).
#pragma once

#include <Eigen/Dense>

#include "kinematics/kin_result.h"

namespace tiplab {

struct LengthDerivatives {
  double length = 0;  // pin-to-pin length L [m]
  double d1 = 0;      // dL/dq [m/rad]
  double d2 = 0;      // d2L/dq2 [m/rad^2]
};

struct AngleDerivatives {
  double angle = 0;  // q [rad]
  double d1 = 0;     // dq/dL [rad/m]
  double d2 = 0;     // d2q/dL2 [rad/m^2]
};

class CylinderJoint {
 public:
  // Points at the reference pose, side-plane coordinates [m].
  CylinderJoint(const Eigen::Vector2d& pivot, const Eigen::Vector2d& base,
                const Eigen::Vector2d& rod);

  // L(q) = sqrt(rb^2 + rr^2 - 2 rb rr cos(phi_ref + q)).
  LengthDerivatives lengthAt(double q) const;
  // The inverse on the reference pose's branch (phi keeps the sign of phi_ref).
  KinResult<AngleDerivatives> angleAt(double length) const;

  double r_base() const { return r_base_; }
  double r_rod() const { return r_rod_; }
  double phi_ref() const { return phi_ref_; }  // signed angle base->rod at q = 0, in (-pi, pi)
  double closureMin() const;                   // |rb - rr|: lengths at or below cannot close
  double closureMax() const;                   // rb + rr

 private:
  double r_base_, r_rod_, phi_ref_;
};

// Signed angle from a to b, counter-clockwise positive, in (-pi, pi].
double SignedAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b);
// Rotation of a side-plane vector by angle (counter-clockwise).
Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double angle);
// 90-degree counter-clockwise rotation (J v), the derivative of Rotate with respect to angle.
inline Eigen::Vector2d Perp(const Eigen::Vector2d& v) { return Eigen::Vector2d(-v.y(), v.x()); }
inline double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace tiplab
