#include <gtest/gtest.h>

#include "estimation/error_scope.h"
#include "sensors/noise.h"
#include "estimation/point_mass_zmp.h"
#include "estimation/sczmp_compensator.h"
#include "estimation_test_support.h"

namespace tiplab {
namespace {

using testing_support::LengthAt;
using testing_support::ModelPaths;

const Eigen::Vector3d kGravity(0, 0, -kStandardGravity);

TEST(SczmpCompensator, ClampsTheDifferenceToTheScope) {
  SczmpCompensator comp(FilterType::kFirstOrder, 5.0, 0.01);
  const Eigen::Vector2d cog(0.1, -0.2), zmp(0.6, -0.7);  // F_diff = (0.5, -0.5)
  Eigen::Vector2d out;
  for (int n = 0; n < 500; ++n) out = comp.step(cog, zmp, FixedErrorScope(0.01));
  EXPECT_NEAR(out.x(), 0.11, 1e-12);
  EXPECT_NEAR(out.y(), -0.21, 1e-12);
  // Inside the scope nothing is clipped.
  for (int n = 0; n < 500; ++n) out = comp.step(cog, cog + Eigen::Vector2d(0.004, 0.0),
                                                FixedErrorScope(0.01));
  EXPECT_NEAR(out.x(), 0.104, 1e-12);
}

TEST(SczmpCompensator, StepInFdiffFollowsTheFilterStepResponse) {
  const double T = 0.01, fc = 5.0, step = 0.02;
  SczmpCompensator comp(FilterType::kButterworth2, fc, T);
  Biquad ref(DesignButterworthLowPass2(fc, 1.0 / T));
  const Eigen::Vector2d cog(0.05, 0.01);
  // At rest first: SCZMP = CoG.
  for (int n = 0; n < 10; ++n) EXPECT_EQ(comp.step(cog, cog, ScopeBox{}), cog);
  Eigen::Vector2d out;
  for (int n = 0; n < 300; ++n) {
    out = comp.step(cog, cog + Eigen::Vector2d(step, -step), ScopeBox{});
    const double r = ref.step(1.0);
    ASSERT_NEAR(out.x() - cog.x(), step * r, 1e-15) << n;
    ASSERT_NEAR(out.y() - cog.y(), -step * r, 1e-15) << n;
  }
  EXPECT_NEAR(out.x(), cog.x() + step, 1e-12);
}

// The kinematic scope contains F_diff for every stroke acceleration inside the spec, and its
// bounds are reached (at corners of the acceleration box).
TEST(ErrorScope, KinematicScopeContainsEveryAdmissibleFdiffAndIsTight) {
  for (const auto& path : ModelPaths()) {
    const ExcavatorModel model = LoadModel(path);
    const ExcavatorKinematics kin(model);
    Eigen::Vector3d amax;
    for (int k = 0; k < 3; ++k) amax[k] = model.cylinders[k].max_acceleration;
    PortableRng rng(DeriveSeed(11, 0));
    for (int posture = 0; posture < 5; ++posture) {
      CylinderState c;
      for (int k = 0; k < 3; ++k) {
        c.length[k] = LengthAt(model, k, 0.1 + 0.8 * rng.uniform());
        c.rate[k] = 0.1 * (rng.uniform() - 0.5) * (model.cylinders[k].stroke_range());
      }
      const SwingState swing{rng.uniform() * 6.0, 0.3, 0.2};
      for (bool rot : {false, true}) {
        const ScopeBox box = KinematicErrorScope(kin, c, swing, amax, rot, kGravity);
        ASSERT_TRUE(box.bounded);
        auto fdiff = [&](const Eigen::Vector3d& acc) {
          CylinderState ca = c;
          ca.accel = acc;
          const auto s = kin.jointsFromCylinders(ca);
          EXPECT_TRUE(s.ok());
          const ZmpResult z =
              PointMassZmp(kin.masses(), CalcMassMotion(kin, s.value, swing, rot), kGravity);
          return Eigen::Vector2d(z.zmp - z.com.head<2>());
        };
        const double tol = 1e-12 * model.undercarriage.track_length;
        for (int n = 0; n < 200; ++n) {
          Eigen::Vector3d acc;
          for (int k = 0; k < 3; ++k) acc[k] = amax[k] * (2.0 * rng.uniform() - 1.0);
          const Eigen::Vector2d f = fdiff(acc);
          EXPECT_GE(f.x(), box.lo.x() - tol);
          EXPECT_LE(f.x(), box.hi.x() + tol);
          EXPECT_GE(f.y(), box.lo.y() - tol);
          EXPECT_LE(f.y(), box.hi.y() + tol);
        }
        Eigen::Vector2d lo = Eigen::Vector2d::Constant(HUGE_VAL), hi = -lo;
        for (int mask = 0; mask < 8; ++mask) {
          Eigen::Vector3d acc;
          for (int k = 0; k < 3; ++k) acc[k] = (mask >> k & 1 ? 1.0 : -1.0) * amax[k];
          const Eigen::Vector2d f = fdiff(acc);
          lo = lo.cwiseMin(f), hi = hi.cwiseMax(f);
        }
        EXPECT_NEAR((lo - box.lo).norm(), 0.0, 1e-12);
        EXPECT_NEAR((hi - box.hi).norm(), 0.0, 1e-12);
        // Non-trivial: the scope has a width.
        EXPECT_GT(box.hi.x() - box.lo.x(), 1e-4 * model.undercarriage.track_length);
      }
    }
  }
}

TEST(ErrorScope, UnboundedScopeDoesNotClamp) {
  const ScopeBox none;
  const Eigen::Vector2d v(3.0, -4.0);
  EXPECT_EQ(none.clamp(v), v);
}

}  // namespace
}  // namespace tiplab
