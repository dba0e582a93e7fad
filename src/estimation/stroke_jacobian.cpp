#include "estimation/stroke_jacobian.h"

#include <cmath>

namespace tiplab {

Eigen::Vector3d StrokeToAngleRates(const ExcavatorKinematics& kin, const MechanismState& s,
                                   const Eigen::Vector3d& length) {
  const double angle[kNumCylinders] = {s.q[0], s.q[1], s.rocker};
  Eigen::Vector3d d1;
  for (int k = 0; k < kNumCylinders; ++k) {
    const CylinderJoint& j = kin.cylinderJoint(static_cast<CylinderId>(k));
    d1[k] = length[k] / (j.r_base() * j.r_rod() * std::sin(j.phi_ref() + angle[k]));
  }
  return d1;
}

}  // namespace tiplab
