#include <gtest/gtest.h>

#include <cmath>

#include "analysis/machine_pose.h"
#include "model/model_loader.h"
#include "model/model_text.h"

namespace tiplab {
namespace {

using testing::ModelPath;

constexpr double kTol = 1e-12;  // rigid rotations of O(1 m) vectors: rounding only

Eigen::Vector3d InU(const ExcavatorModel& m, const PlanePoint& p) {
  return Eigen::Vector3d(m.swing.axis_x + p.x(), m.mechanism_y, m.swing.bearing_height + p.y());
}

TEST(MachinePose, ReferencePoseIsTheModelFilesPins) {
  const ExcavatorModel m = LoadModel(ModelPath("full_size.yaml"));
  const ExcavatorKinematics kin(m);
  const MachinePose pose = CalcMachinePose(kin, Eigen::Vector3d::Zero(), 0.0);
  EXPECT_TRUE(pose[PosePoint::kA1].isApprox(InU(m, m.pins.boom_foot), kTol));
  EXPECT_TRUE(pose[PosePoint::kB3].isApprox(InU(m, m.pins.arm_pivot), kTol));
  EXPECT_TRUE(pose[PosePoint::kC4].isApprox(InU(m, m.pins.bucket_pivot), kTol));
  EXPECT_TRUE(pose[PosePoint::kE1].isApprox(InU(m, m.pins.rocker_link), kTol));
  EXPECT_TRUE(pose[PosePoint::kD1].isApprox(InU(m, m.pins.link_bucket), kTol));
  EXPECT_TRUE(pose[PosePoint::kD2].isApprox(InU(m, m.pins.bucket_tip), kTol));
}

TEST(MachinePose, MovedPoseKeepsLinkLengthsAndSwingsAboutTheAxis) {
  const ExcavatorModel m = LoadModel(ModelPath("full_size.yaml"));
  const ExcavatorKinematics kin(m);
  const Eigen::Vector3d q(0.3, -0.4, 0.2);
  const MachinePose at0 = CalcMachinePose(kin, q, 0.0);
  const MachinePose at90 = CalcMachinePose(kin, q, 0.5 * M_PI);
  const MachinePose ref = CalcMachinePose(kin, Eigen::Vector3d::Zero(), 0.0);
  const auto len = [](const MachinePose& p, PosePoint a, PosePoint b) { return (p[a] - p[b]).norm(); };
  EXPECT_NEAR(len(at0, PosePoint::kA1, PosePoint::kB3), len(ref, PosePoint::kA1, PosePoint::kB3), 1e-12);
  EXPECT_NEAR(len(at0, PosePoint::kB3, PosePoint::kC4), len(ref, PosePoint::kB3, PosePoint::kC4), 1e-12);
  EXPECT_NEAR(len(at0, PosePoint::kE1, PosePoint::kD1), len(ref, PosePoint::kE1, PosePoint::kD1), 1e-9);
  // The bucket tip where the kinematics puts it.
  MechanismState s;
  s.q = q;
  const Eigen::Vector2d tip = kin.bucketTip(kin.completeLinkage(s).value);
  EXPECT_NEAR(at0[PosePoint::kD2].x(), m.swing.axis_x + tip.x(), 1e-12);
  EXPECT_NEAR(at0[PosePoint::kD2].z(), m.swing.bearing_height + tip.y(), 1e-12);
  // Swinging 90 deg turns x_S into y_U about the axis (axis_x, 0).
  const Eigen::Vector3d r0 = at0[PosePoint::kD2] - Eigen::Vector3d(m.swing.axis_x, 0, 0);
  const Eigen::Vector3d r90 = at90[PosePoint::kD2] - Eigen::Vector3d(m.swing.axis_x, 0, 0);
  EXPECT_NEAR(r90.x(), -r0.y(), 1e-12);
  EXPECT_NEAR(r90.y(), r0.x(), 1e-12);
  EXPECT_NEAR(r90.z(), r0.z(), 1e-12);
}

}  // namespace
}  // namespace tiplab
