#include "kinematics/cylinder_joint.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tiplab {
namespace {

// A right-angled triangle at the reference: pivot at the origin, base pin 3 m along x, rod pin
// 4 m along z: L = 5 m, and the law of cosines is exact in doubles.
TEST(CylinderJoint, RightTriangleByHand) {
  const CylinderJoint j({0, 0}, {3, 0}, {0, 4});
  EXPECT_NEAR(j.lengthAt(0.0).length, 5.0, 1e-15);
  EXPECT_NEAR(j.phi_ref(), M_PI / 2, 1e-15);
  // dL/dq = rb rr sin(phi) / L = 12 / 5.
  EXPECT_NEAR(j.lengthAt(0.0).d1, 12.0 / 5.0, 1e-14);
  const auto a = j.angleAt(5.0);
  ASSERT_TRUE(a.ok());
  EXPECT_NEAR(a.value.angle, 0.0, 1e-15);
  EXPECT_NEAR(a.value.d1, 5.0 / 12.0, 1e-14);
}

TEST(CylinderJoint, UnreachableLengthIsReportedNotNan) {
  const CylinderJoint j({0, 0}, {3, 0}, {0, 4});
  const auto a = j.angleAt(7.5);
  EXPECT_FALSE(a.ok());
  EXPECT_EQ(a.status, KinStatus::kUnreachable);
  EXPECT_NE(a.reason.find("cannot close"), std::string::npos);
}

}  // namespace
}  // namespace tiplab
