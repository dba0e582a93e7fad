#include "analysis/machine_pose.h"

#include <fmt/format.h>

#include "common/input_error.h"

namespace tiplab {

const char* PosePointName(PosePoint p) {
  static const char* names[kNumPosePoints] = {"swing_base", "swing_top", "A1", "A2", "B1",
                                              "B2",         "B3",        "C1", "C2", "C3",
                                              "C4",         "E1",        "D1", "D2"};
  return names[static_cast<int>(p)];
}

MachinePose CalcMachinePose(const ExcavatorKinematics& kin, const Eigen::Vector3d& q,
                            double swing) {
  const ExcavatorModel& m = kin.model();
  MechanismState s;
  s.q = q;
  const auto linked = kin.completeLinkage(s);
  if (!linked.ok()) {
    throw InputError(
        fmt::format("pose at q = ({}, {}, {}) rad: {}", q[0], q[1], q[2], linked.reason));
  }
  const MechanismPins& p = m.pins;
  const Eigen::Vector3d p_UoSo_U(m.swing.axis_x, 0, m.swing.bearing_height);
  const Eigen::Matrix3d R_US = Eigen::AngleAxisd(swing, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const auto to_U = [&](const Eigen::Vector2d& x) {
    return Eigen::Vector3d(p_UoSo_U + R_US * Eigen::Vector3d(x.x(), m.mechanism_y, x.y()));
  };
  const auto on = [&](Link link, const PlanePoint& ref) {
    return to_U(kin.pointOnLink(link, ref, linked.value));
  };
  MachinePose out;
  out.p_U[0] = Eigen::Vector3d(m.swing.axis_x, 0, 0);
  out.p_U[1] = p_UoSo_U;
  out.p_U[2] = to_U(p.boom_foot);
  out.p_U[3] = to_U(p.boom_cylinder_base);
  out.p_U[4] = on(Link::kBoom, p.boom_cylinder_rod);
  out.p_U[5] = on(Link::kBoom, p.arm_cylinder_base);
  out.p_U[6] = on(Link::kBoom, p.arm_pivot);
  out.p_U[7] = on(Link::kArm, p.arm_cylinder_rod);
  out.p_U[8] = on(Link::kArm, p.bucket_cylinder_base);
  out.p_U[9] = on(Link::kArm, p.rocker_pivot);
  out.p_U[10] = on(Link::kArm, p.bucket_pivot);
  out.p_U[11] = on(Link::kRocker, p.rocker_link);
  out.p_U[12] = on(Link::kBucket, p.link_bucket);
  out.p_U[13] = on(Link::kBucket, p.bucket_tip);
  return out;
}

}  // namespace tiplab
