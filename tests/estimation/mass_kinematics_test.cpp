#include "estimation/mass_kinematics.h"

#include <gtest/gtest.h>

#include "sensors/noise.h"
#include "estimation_test_support.h"

namespace tiplab {
namespace {

// Same arithmetic as ExcavatorKinematics in a different order: a few ulp of the largest term.
constexpr double kRelTol = 1e-12;

TEST(MassKinematics, EqualsBodyMotionsOfExcavatorKinematics) {
  for (const auto& path : testing_support::ModelPaths()) {
    const ExcavatorModel model = LoadModel(path);
    const ExcavatorKinematics kin(model);
    MassKinematics mk(kin);
    PortableRng rng(DeriveSeed(3, 0));
    const double scale = model.undercarriage.track_length;
    for (int n = 0; n < 50; ++n) {
      CylinderState c;
      for (int k = 0; k < 3; ++k) {
        c.length[k] = testing_support::LengthAt(model, k, 0.05 + 0.9 * rng.uniform());
        c.rate[k] = rng.normal(0, 0.2 * scale);
        c.accel[k] = rng.normal(0, 2.0 * scale);
      }
      const SwingState swing{rng.normal(0, 2), rng.normal(0, 0.5), rng.normal(0, 1)};
      const auto s = kin.jointsFromCylinders(c);
      ASSERT_TRUE(s.ok());
      const BodyMotions ref = kin.calcBodyMotions(s.value, swing);
      const MassMotion ref_rot = CalcMassMotion(kin, s.value, swing, true);
      mk.setPosture(s.value, swing.angle);
      MassMotion got;
      mk.motion(s.value, swing.rate, swing.accel, true, &got);
      for (int i = 0; i < kNumBodies; ++i) {
        EXPECT_LT((got.bodies[i].com - ref[i].com).norm(), kRelTol * scale) << i;
        EXPECT_LT((got.bodies[i].com_vel - ref[i].com_vel).norm(), kRelTol * (1 + ref[i].com_vel.norm())) << i;
        EXPECT_LT((got.bodies[i].com_acc - ref[i].com_acc).norm(), kRelTol * (1 + ref[i].com_acc.norm())) << i;
      }
      EXPECT_LT((got.hdot_xy - ref_rot.hdot_xy).norm(), kRelTol * (1 + ref_rot.hdot_xy.norm()));
      EXPECT_LT((mk.calcCentreOfMass() - kin.calcCentreOfMass(s.value, swing)).norm(), kRelTol * scale);
      // The acceleration part equals the full motion with the rates set to zero.
      MechanismState still = s.value;
      still.qd.setZero();
      still.rocker_d = still.link_d = 0;
      MassMotion full, part;
      mk.motion(still, 0.0, 0.0, true, &full);
      mk.accelerationPart(s.value, true, &part);
      for (int i = 0; i < kNumBodies; ++i) {
        EXPECT_LT((full.bodies[i].com_acc - part.bodies[i].com_acc).norm(),
                  kRelTol * (1 + full.bodies[i].com_acc.norm()));
      }
      EXPECT_LT((full.hdot_xy - part.hdot_xy).norm(), kRelTol * (1 + full.hdot_xy.norm()));
      const ZmpSums ref_sums = ZmpMomentSums(mk.masses(), part, Eigen::Vector3d::Zero());
      const ZmpSums sums = mk.calcAccelerationSums(s.value, true);
      const double sum_scale = 1 + std::abs(ref_sums.fz) + std::abs(ref_sums.mx);
      EXPECT_NEAR(sums.fz, ref_sums.fz, kRelTol * sum_scale);
      EXPECT_NEAR(sums.mx, ref_sums.mx, kRelTol * sum_scale);
      EXPECT_NEAR(sums.my, ref_sums.my, kRelTol * sum_scale);
    }
  }
}

}  // namespace
}  // namespace tiplab
