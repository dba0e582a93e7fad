// dq/dL of each cylinder at a mechanism state, without inverting the triangle again: for the
// triangle pivot - base pin - rod pin, L^2 = rb^2 + rr^2 - 2 rb rr cos(phi), phi = phi_ref + q,
// so dq/dL = L / (rb rr sin(phi)) (as in CylinderJoint::angleAt). q is the boom and arm joint
// angle for their cylinders and the rocker angle for the bucket cylinder.
#pragma once

#include <Eigen/Dense>

#include "kinematics/excavator_kinematics.h"

namespace tiplab {

Eigen::Vector3d StrokeToAngleRates(const ExcavatorKinematics& kin, const MechanismState& s,
                                   const Eigen::Vector3d& length);

}  // namespace tiplab
