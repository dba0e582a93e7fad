#include <gtest/gtest.h>

#include <memory>

#include "estimation/differentiator.h"
#include "estimation/estimator_factory.h"
#include "estimation/point_mass_zmp.h"
#include "estimation_test_support.h"
#include "sample_stream.h"

namespace tiplab {
namespace {

using testing_support::LengthAt;
using testing_support::ModelPaths;
using testing_support::StrokeTrajectory;

// At rest every acceleration is zero, so ZMP = CoG up to round-off of sums over bodies.
constexpr double kRestTol = 1e-12;  // [m]

std::vector<std::pair<std::string, EstimatorParams>> AllConfigurations() {
  std::vector<std::pair<std::string, EstimatorParams>> out;
  for (const auto& name : EstimatorNames()) out.push_back({name, EstimatorParams{}});
  EstimatorParams measured;
  measured.accel_source = AccelSource::kMeasured;
  measured.rotational_inertia = true;
  out.push_back({"zmp", measured});
  out.push_back({"sczmp", measured});
  EstimatorParams first_order = measured;
  first_order.filter = FilterType::kFirstOrder;
  first_order.scope_mode = ScopeMode::kFixed;
  out.push_back({"sczmp", first_order});
  EstimatorParams sg;
  sg.differentiation.method = DiffMethod::kSavitzkyGolay;
  sg.differentiation.window = 9;
  sg.differentiation.order = 3;
  out.push_back({"zmp", sg});
  return out;
}

TEST(Estimators, AtRestEveryEstimatorEqualsTheCog) {
  for (const auto& path : ModelPaths()) {
    const ExcavatorModel model = LoadModel(path);
    const ExcavatorKinematics kin(model);
    const double fractions[4][3] = {{0.5, 0.5, 0.5}, {0.1, 0.9, 0.2}, {0.9, 0.1, 0.8},
                                    {0.3, 0.6, 0.95}};
    for (const auto& f : fractions) {
      for (double swing : {0.0, 0.9, -2.5}) {
        SensorSample s;
        for (int k = 0; k < 3; ++k) s.length[k] = LengthAt(model, k, f[k]);
        s.swing.angle = swing;
        s.has_joint_accel = true;  // zero, as measured at rest
        CylinderState c;
        c.length = s.length;
        const auto joints = kin.jointsFromCylinders(c);
        ASSERT_TRUE(joints.ok()) << joints.reason;
        const Eigen::Vector3d com = kin.calcCentreOfMass(joints.value, s.swing);
        // The pressures that hold the pose (load_sensing reads them; the others ignore them).
        testing_support::SetInverseDynamicsPressures(kin, joints.value, s.swing, &s);
        for (const auto& [name, params] : AllConfigurations()) {
          auto est = MakeEstimator(name, params, kin);
          Estimate e;
          for (int n = 0; n < 300; ++n) {
            s.time = n * params.sample_period;
            e = est->update(s);
          }
          ASSERT_TRUE(e.valid) << name;
          // load_sensing goes through the pressures, areas and a wrench solve (forces of up to
          // 1e6 N on the full-size machine): round-off of 1e-10 m.
          const double tol = name == "load_sensing" ? 1e-10 : kRestTol;
          EXPECT_NEAR(e.point.x(), com.x(), tol) << model.name << " " << name;
          EXPECT_NEAR(e.point.y(), com.y(), tol) << model.name << " " << name;
        }
      }
    }
  }
}

// Point-mass ZMP computed independently: mass-centre positions from calcBodyMotions at t and t +- h
// (positions only), accelerations by central differences, then eq. 17 / 18 (typo fixed).
Eigen::Vector2d IndependentZmp(const ExcavatorKinematics& kin, const StrokeTrajectory& traj,
                               double t) {
  const double h = 1e-4;
  BodyMotions b[3];
  for (int j = 0; j < 3; ++j) {
    const double tj = t + (j - 1) * h;
    CylinderState c;
    c.length = traj.at(tj).length;
    const auto s = kin.jointsFromCylinders(c);
    EXPECT_TRUE(s.ok());
    b[j] = kin.calcBodyMotions(s.value, SwingState{traj.swingAt(tj).angle, 0, 0});
  }
  double num_x = 0, num_y = 0, den = 0;
  for (int i = 0; i < kNumBodies; ++i) {
    const double m = kin.masses()[i];
    const Eigen::Vector3d p = b[1][i].com;
    const Eigen::Vector3d a = (b[2][i].com - 2.0 * p + b[0][i].com) / (h * h);
    den += m * (a.z() + kStandardGravity);
    num_x += m * (a.z() + kStandardGravity) * p.x() - m * a.x() * p.z();
    num_y += m * (a.z() + kStandardGravity) * p.y() - m * a.y() * p.z();
  }
  return Eigen::Vector2d(num_x / den, num_y / den);
}

TEST(Estimators, ZmpWithExactAccelerationsMatchesIndependentPointMassZmp) {
  for (const auto& path : ModelPaths()) {
    const ExcavatorModel model = LoadModel(path);
    const ExcavatorKinematics kin(model);
    // Brisk but feasible motion: about 1 m/s^2 peak stroke acceleration on the scale model,
    // 2 m/s^2 on the full-size machine.
    const bool small = model.undercarriage.track_length < 1.0;
    StrokeTrajectory traj = StrokeTrajectory::For(model, 0.35, small ? 0.8 : 0.3);
    traj.swing_amp = 0.6;
    traj.swing_w = 2.0;
    EstimatorParams p;
    p.accel_source = AccelSource::kMeasured;
    p.sample_period = 0.001;
    auto zmp = MakeEstimator("zmp", p, kin);
    // The estimator differentiates the lengths for the rates (one_sided2: error ~ T^2 L'''/3,
    // entering through the velocity-squared terms) and the finite differences of the reference
    // carry h^2 and round-off errors: allow 1e-6 of the support length (seen: 1.4e-7 m of 0.2 m
    // on the scale model, 1.6e-6 m of 4.5 m full size; a missing or wrong-signed term of eq. 17
    // shows as millimetres).
    const double tol = 1e-6 * model.undercarriage.track_length;
    double worst = 0;
    // Start with the true history: feed from t = -0.01 so the differentiator is warmed up.
    for (int n = -10; n <= 1500; ++n) {
      const double t = n * p.sample_period;
      const CylinderState c = traj.at(t);
      SensorSample s;
      s.time = t;
      s.length = c.length;
      s.has_stroke_accel = true;
      s.stroke_accel = c.accel;
      s.swing = traj.swingAt(t);
      const Estimate e = zmp->update(s);
      if (n <= 0) continue;
      ASSERT_TRUE(e.valid) << model.name << " t = " << t;
      const Eigen::Vector2d ref = IndependentZmp(kin, traj, t);
      worst = std::max(worst, (e.point - ref).norm());
    }
    EXPECT_LT(worst, tol) << model.name;
    // The dynamic part is not negligible: the check is not passed by the CoG alone.
    EXPECT_GT(worst, 0.0);
  }
}

// The joint-acceleration route (completeLinkage) and the stroke-acceleration route
// (jointsFromCylinders) agree when the joint accelerations are those of the same strokes at the
// estimator's own (differentiated) rates.
TEST(Estimators, ZmpFromJointAccelerationsEqualsZmpFromStrokeAccelerations) {
  const ExcavatorModel model = LoadModel(ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  const StrokeTrajectory traj = StrokeTrajectory::For(model, 0.3, 1.0);
  EstimatorParams p;
  p.accel_source = AccelSource::kMeasured;
  p.rotational_inertia = true;
  auto by_stroke = MakeEstimator("zmp", p, kin);
  auto by_joint = MakeEstimator("zmp", p, kin);
  std::array<Differentiator, 3> rates{Differentiator(p.differentiation, p.sample_period),
                                      Differentiator(p.differentiation, p.sample_period),
                                      Differentiator(p.differentiation, p.sample_period)};
  double worst = 0;
  for (int n = 0; n < 300; ++n) {
    const double t = n * p.sample_period;
    CylinderState c = traj.at(t);
    for (int k = 0; k < 3; ++k) c.rate[k] = rates[k].step(c.length[k]).d1;
    const auto joints = kin.jointsFromCylinders(c);
    ASSERT_TRUE(joints.ok());
    SensorSample s;
    s.time = t;
    s.length = c.length;
    s.has_stroke_accel = true;
    s.stroke_accel = c.accel;
    const Estimate a = by_stroke->update(s);
    s.has_stroke_accel = false;
    s.has_joint_accel = true;
    s.joint_accel = joints.value.qdd;
    const Estimate b = by_joint->update(s);
    ASSERT_TRUE(a.valid && b.valid);
    worst = std::max(worst, (a.point - b.point).norm());
  }
  // Round-off of the four-bar solved forwards and backwards (about 1e-15 rad) through 1/T^0.
  EXPECT_LT(worst, 1e-12);
}

// A tilted undercarriage at rest (pitch p, front down): gravity in U is g (sin p, 0, -cos p), so
// the zero-moment point on U's ground plane moves forward by z_G tan p.
TEST(Estimators, KalmanZmpWithImuTiltsGravity) {
  const ExcavatorModel model = LoadModel(ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  EstimatorParams p;
  p.kalman.use_imu = true;
  auto est = MakeEstimator("kalman_zmp", p, kin);
  SensorSample s;
  for (int k = 0; k < 3; ++k) s.length[k] = LengthAt(model, k, 0.4);
  s.has_imu = true;
  s.imu.pitch = 0.05;
  CylinderState c;
  c.length = s.length;
  const Eigen::Vector3d com = kin.calcCentreOfMass(kin.jointsFromCylinders(c).value, s.swing);
  Estimate e;
  for (int n = 0; n < 300; ++n) e = est->update(s);
  EXPECT_NEAR(e.point.x(), com.x() + com.z() * std::tan(0.05), kRestTol);
  EXPECT_NEAR(e.point.y(), com.y(), kRestTol);
  // Without the IMU flag in the sample, gravity stays vertical.
  est->reset();
  s.has_imu = false;
  for (int n = 0; n < 300; ++n) e = est->update(s);
  EXPECT_NEAR(e.point.x(), com.x(), kRestTol);
}

TEST(Estimators, MeasuredSourceWithoutAccelerationsIsInvalid) {
  const ExcavatorModel model = LoadModel(ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  EstimatorParams p;
  p.accel_source = AccelSource::kMeasured;
  auto zmp = MakeEstimator("zmp", p, kin);
  SensorSample s;
  for (int k = 0; k < 3; ++k) s.length[k] = LengthAt(model, k, 0.5);
  const Estimate e = zmp->update(s);
  EXPECT_FALSE(e.valid);
  EXPECT_TRUE(e.warning);
}

TEST(Estimators, UnreachableLengthsGiveAnInvalidEstimateNotNan) {
  const ExcavatorModel model = LoadModel(ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  for (const auto& name : EstimatorNames()) {
    auto est = MakeEstimator(name, EstimatorParams{}, kin);
    SensorSample s;
    s.length = Eigen::Vector3d(10.0, 10.0, 10.0);
    const Estimate e = est->update(s);
    EXPECT_FALSE(e.valid) << name;
    EXPECT_TRUE(std::isfinite(e.point.x())) << name;
  }
}

TEST(Estimators, FactoryRejectsUnknownName) {
  const ExcavatorModel model = LoadModel(ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  try {
    MakeEstimator("zmpp", EstimatorParams{}, kin);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("known: cog, zmp, sczmp, kalman_zmp"), std::string::npos);
  }
}

}  // namespace
}  // namespace tiplab
