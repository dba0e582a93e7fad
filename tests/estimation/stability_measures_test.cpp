#include "estimation/stability_measures.h"

#include <gtest/gtest.h>

#include <cmath>

namespace tiplab {
namespace {

const SupportRectangle kRect{1.0, 0.5};
const Eigen::Vector3d kWeight(0, 0, -100.0);

TEST(StabilityMeasures, EdgeMarginsByHand) {
  const EdgeMargins m = EdgeMarginsOf(kRect, Eigen::Vector2d(0.25, -0.1));
  EXPECT_DOUBLE_EQ(m.front, 0.75);
  EXPECT_DOUBLE_EQ(m.rear, 1.25);
  EXPECT_DOUBLE_EQ(m.left, 0.6);
  EXPECT_DOUBLE_EQ(m.right, 0.4);
  EXPECT_DOUBLE_EQ(m.min(), 0.4);
  EXPECT_DOUBLE_EQ(NormalizedMargin(kRect, Eigen::Vector2d(0.25, -0.1)), 0.75);
  EXPECT_LT(NormalizedMargin(kRect, Eigen::Vector2d(1.2, 0.0)), 0.0);
}

TEST(StabilityMeasures, ForceAngleByHand) {
  // Weight through the centre at height h: the smallest theta |d| is at a long side (y edges):
  // theta = atan(0.5 / h), |d| = 0.5 (moment arm of a vertical force about the edge).
  const double h = 0.8;
  const double beta = ForceAngleMeasure(kRect, Eigen::Vector3d(0, 0, h), kWeight);
  EXPECT_NEAR(beta, std::atan(0.5 / h) * 0.5 * 100.0, 1e-12);
}

TEST(StabilityMeasures, ForceAngleChangesSignAtTheEdge) {
  const double h = 0.8;
  EXPECT_GT(ForceAngleMeasure(kRect, Eigen::Vector3d(0.99, 0, h), kWeight), 0.0);
  EXPECT_NEAR(ForceAngleMeasure(kRect, Eigen::Vector3d(1.0, 0, h), kWeight), 0.0, 1e-12);
  EXPECT_LT(ForceAngleMeasure(kRect, Eigen::Vector3d(1.01, 0, h), kWeight), 0.0);
  // A forward inertial force tips the machine over the front edge with the CoM still inside:
  // the line of action through (0.5, 0, 0.8) with slope 0.8 horizontal per vertical meets the
  // ground at x = 0.5 + 0.8 * 0.8 = 1.14 > 1.
  EXPECT_LT(ForceAngleMeasure(kRect, Eigen::Vector3d(0.5, 0, h), Eigen::Vector3d(80, 0, -100)),
            0.0);
}

TEST(StabilityMeasures, CompleteEstimateWarnsBelowThreshold) {
  Estimate e;
  e.valid = true;
  e.point = Eigen::Vector2d(0.95, 0.0);
  CompleteEstimate(kRect, 1.0, 0.1, kWeight, 0.8, &e);
  EXPECT_TRUE(e.warning);
  EXPECT_GT(e.fasm, 0.0);
  e.point = Eigen::Vector2d(0.5, 0.0);
  CompleteEstimate(kRect, 1.0, 0.1, kWeight, 0.8, &e);
  EXPECT_FALSE(e.warning);
  EXPECT_NEAR(e.margins.front, 0.5, 1e-15);
}

}  // namespace
}  // namespace tiplab
