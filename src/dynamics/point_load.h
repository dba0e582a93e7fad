// An external load hanging on a point of a body: a force along gravity (a weight the model's
// masses do not include: a lifted load, a test weight) whose magnitude follows
//   F(t) = initial + rate * max(t, 0)   [N]   (held at `initial` while settling, t < 0).
// The point is given like every point of the mechanism: reference-pose coordinates in S.
#pragma once

#include <Eigen/Dense>

#include "kinematics/excavator_kinematics.h"

namespace tiplab {

struct PointLoad {
  BodyIndex body = BodyIndex::kArm;  // the body the load hangs on
  Eigen::Vector3d point_S =
      Eigen::Vector3d::Zero();  // on it, S coordinates at the reference pose [m]
  double initial = 0;           // [N], >= 0
  double rate = 0;              // [N/s], >= 0

  double forceAt(double t) const { return initial + rate * (t > 0 ? t : 0.0); }
};

}  // namespace tiplab
