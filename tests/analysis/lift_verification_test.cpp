// The lift chart's static tipping load against the Simbody ground truth, and the external point
// load of the ground truth against statics.
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/lift_verification.h"
#include "dynamics/simulate.h"
#include "model/model_loader.h"
#include "model/model_text.h"

namespace tiplab {
namespace {

using testing::ModelPath;

// A ground stiff enough to stand for concrete on the scale model: 35 kg on 0.1 m^2 sinks 3 um.
ExcavatorModel StiffGround(ExcavatorModel m) {
  m.ground.stiffness = 1e9;
  return m;
}

TEST(PointLoad, CentreOfPressureMovesByTheLoadsMoment) {
  const ExcavatorModel m = StiffGround(LoadModel(ModelPath("paper_scale.yaml")));
  const LiftChartCalculator calc(m, LiftChartOptions{});
  const LiftPosture posture = calc.findPosture(0.40, 0.20);
  ASSERT_TRUE(posture.reachable) << posture.reason;
  Scenario sc;
  sc.name = "point load at rest";
  sc.duration = 0.5;
  sc.settle_time = 1.5;
  sc.output_rate = 100;
  sc.drive = DriveMode::kKinematic;
  const auto cyl = calc.kinematics().cylindersFromJoints(posture.joints);
  for (int i = 0; i < 3; ++i) {
    sc.initial_stroke[i] = cyl.value.length[i] - m.cylinders[i].length_min;
    sc.commands[i] = MakeHoldCommand();
  }
  constexpr double kLoad = 20.0;  // [N], about a sixth of the tipping load here
  PointLoad load;
  load.body = BodyIndex::kArm;
  load.point_S = Eigen::Vector3d(m.pins.bucket_pivot.x(), m.mechanism_y, m.pins.bucket_pivot.y());
  load.initial = kLoad;
  sc.point_loads = {load};
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  ASSERT_FALSE(res.records.empty());
  double weight = 0;
  for (double mass : sys.kinematics().masses()) weight += mass * sc.gravity;
  for (const TruthRecord& r : res.records) {
    // Newton with the load: 1e-9 of the weight, as the ground-truth tests ask without it.
    EXPECT_LT(r.newton_residual, 1e-9 * weight) << "t = " << r.t;
    EXPECT_NEAR(r.external_force_G.z(), -kLoad, 1e-12);
  }
  // At rest: the CoP is the weighted mean of the mass centres and the load point (statics in
  // the test: x = (sum m g x_i + F x_load) / (sum m g + F)).
  const TruthRecord& r = res.records.back();
  const Eigen::Vector3d o_S(m.swing.axis_x, 0, m.swing.bearing_height);
  const Eigen::Vector2d c4 = calc.kinematics().pointOnLink(Link::kArm, m.pins.bucket_pivot,
                                                           posture.joints);
  double sum = 0;
  for (int i = 0; i < kNumBodies; ++i) sum += sys.kinematics().masses()[i] * sc.gravity * r.com_G[i].x();
  const double x_load = r.p_GUo.x() + o_S.x() + c4.x();  // level to ~1e-5 rad here
  const double expected = (sum + kLoad * x_load) / (weight + kLoad);
  // 0.05 mm: the machine still rocks at 1e-6 of its weight after settling, and the load point's
  // x ignores a tilt of order 1e-5 rad over 0.5 m.
  EXPECT_NEAR(r.cop_G.x(), expected, 5e-5);
  // Without the load the CoP would be 20 N * lever / weight further back: the test can fail.
  EXPECT_GT(std::abs(expected - sum / weight), 50 * 5e-5);
  // The full-dynamics ZMP counts the load too.
  EXPECT_NEAR(r.zmp_G.x(), r.cop_G.x(), 1e-9);
}

TEST(LiftVerification, SimulatedTippingLoadMatchesTheStaticOneOnStiffGround) {
  const ExcavatorModel m = StiffGround(LoadModel(ModelPath("paper_scale.yaml")));
  for (LiftDirection d : {LiftDirection::kFront, LiftDirection::kSide}) {
    // A 4 s ramp is quasi-static for this machine (its rocking period on this ground is about
    // 20 ms) and keeps the test short.
    LiftVerificationOptions o;
    o.duration = 4.0;
    o.settle_time = 0.5;
    o.output_rate = 250;
    const LiftVerification v = VerifyTippingLoad(m, 0.45, 0.20, d, o);
    ASSERT_TRUE(v.reached) << v.failure;
    EXPECT_LE(std::abs(v.simulated_load - v.static_result.tipping_load), v.bound)
        << LiftDirectionName(d) << ": simulated " << v.simulated_load << " N, static "
        << v.static_result.tipping_load << " N, tilt " << v.tilt;
    // Compliance tips the machine early, never late: the tilt moves the mass centre out.
    EXPECT_LT(v.simulated_load, v.static_result.tipping_load * (1 + o.numerical_margin));
    // The bound is not vacuous: the tilt at the point of no return is a few degrees at most.
    EXPECT_LT(v.bound, 0.2 * v.static_result.tipping_load) << LiftDirectionName(d);
  }
}

}  // namespace
}  // namespace tiplab
