#include "estimation/stability_measures.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sensors/noise.h"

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

// The formula of reference-data.md s. 4 written out literally (projection matrices, acos, sigma),
// against the implementation (atan2, pruning by a lower bound) on random points and forces.
double LiteralFasm(const SupportRectangle& r, const Eigen::Vector3d& p_c,
                   const Eigen::Vector3d& f_r) {
  const double lx = r.half_length, wy = r.half_width;
  const Eigen::Vector3d p[4] = {{-lx, -wy, 0}, {lx, -wy, 0}, {lx, wy, 0}, {-lx, wy, 0}};
  double beta = HUGE_VAL;
  for (int i = 0; i < 4; ++i) {
    const Eigen::Vector3d a = (p[(i + 1) % 4] - p[i]).normalized();
    const Eigen::Matrix3d proj = Eigen::Matrix3d::Identity() - a * a.transpose();
    const Eigen::Vector3d l = proj * (p[(i + 1) % 4] - p_c), f = proj * f_r;
    const Eigen::Vector3d fh = f.normalized();
    const double sigma = l.cross(f).dot(a) >= 0 ? 1.0 : -1.0;
    const double theta = sigma * std::acos(std::clamp(fh.dot(l.normalized()), -1.0, 1.0));
    const Eigen::Vector3d d = -l + l.dot(fh) * fh;
    beta = std::min(beta, theta * d.norm() * f_r.norm());
  }
  return beta;
}

TEST(StabilityMeasures, ForceAngleEqualsTheLiteralFormula) {
  PortableRng rng(DeriveSeed(21, 0));
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d p_c(2.4 * rng.uniform() - 1.2, 1.4 * rng.uniform() - 0.7,
                              0.05 + rng.uniform());
    const Eigen::Vector3d f(rng.normal(0, 40), rng.normal(0, 40), -100 + rng.normal(0, 20));
    // acos loses digits near 0 and pi: compare to 1e-6 of the scale |f| * size.
    EXPECT_NEAR(ForceAngleMeasure(kRect, p_c, f), LiteralFasm(kRect, p_c, f), 1e-6 * 100.0)
        << n;
  }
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
