#include "kinematics/cylinder_joint.h"

#include <cmath>
#include <sstream>

namespace tiplab {

double SignedAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(Cross(a, b), a.dot(b));
}

Eigen::Vector2d Rotate(const Eigen::Vector2d& v, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return Eigen::Vector2d(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

CylinderJoint::CylinderJoint(const Eigen::Vector2d& pivot, const Eigen::Vector2d& base,
                             const Eigen::Vector2d& rod)
    : r_base_((base - pivot).norm()),
      r_rod_((rod - pivot).norm()),
      phi_ref_(SignedAngle(base - pivot, rod - pivot)) {}

double CylinderJoint::closureMin() const { return std::abs(r_base_ - r_rod_); }
double CylinderJoint::closureMax() const { return r_base_ + r_rod_; }

LengthDerivatives CylinderJoint::lengthAt(double q) const {
  const double k = r_base_ * r_rod_;
  const double phi = phi_ref_ + q;
  LengthDerivatives out;
  out.length = std::sqrt(r_base_ * r_base_ + r_rod_ * r_rod_ - 2.0 * k * std::cos(phi));
  // From L^2 = rb^2 + rr^2 - 2 k cos(phi): L L' = k sin(phi), L'^2 + L L'' = k cos(phi).
  out.d1 = k * std::sin(phi) / out.length;
  out.d2 = (k * std::cos(phi) - out.d1 * out.d1) / out.length;
  return out;
}

KinResult<AngleDerivatives> CylinderJoint::angleAt(double length) const {
  const double k = r_base_ * r_rod_;
  const double c = (r_base_ * r_base_ + r_rod_ * r_rod_ - length * length) / (2.0 * k);
  if (!(length > 0) || std::abs(c) > 1.0) {
    std::ostringstream os;
    os << "cylinder length " << length << " m cannot close the triangle (possible range "
       << closureMin() << " to " << closureMax() << " m)";
    return KinResult<AngleDerivatives>::Fail(KinStatus::kUnreachable, os.str());
  }
  const double sign = phi_ref_ >= 0 ? 1.0 : -1.0;
  const double phi = sign * std::acos(c);
  const double s = std::sin(phi);
  // At sin(phi) = 0 the pins are collinear: dq/dL is unbounded. 1e-9 keeps dq/dL finite
  // (below 1e9 L/k) without rejecting any posture a real machine reaches.
  if (std::abs(s) < 1e-9) {
    std::ostringstream os;
    os << "cylinder length " << length << " m puts the cylinder in line with its pivot";
    return KinResult<AngleDerivatives>::Fail(KinStatus::kSingular, os.str());
  }
  AngleDerivatives out;
  out.angle = phi - phi_ref_;
  // dphi/dL = L / (k sin phi); differentiate once more, using dphi/dL itself.
  out.d1 = length / (k * s);
  out.d2 = 1.0 / (k * s) - length * std::cos(phi) / (k * s * s) * out.d1;
  return KinResult<AngleDerivatives>::Ok(out);
}

}  // namespace tiplab
