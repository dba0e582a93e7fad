// The `realistic` sensor set: exact where its errors are zero, its errors where they are not,
// and blind to what a machine cannot measure (the truth's joint rates and accelerations).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "../dynamics/dynamics_test_util.h"
#include "dynamics/simulate.h"
#include "estimation/estimator_factory.h"
#include "sensors/sensor_model.h"

namespace tiplab {
namespace {

// A short truth with boom, arm and swing motion (kinematic drive, 0.6 s at 1 kHz).
const SimulationResult& Truth() {
  static const SimulationResult res = [] {
    const ExcavatorModel m = testing::BundledModel("paper_scale");
    const std::string cmd =
        "    boom: {type: sinusoid, amplitude: 0.05, frequency: 1.0, phase_deg: 0}\n"
        "    arm: {type: sinusoid, amplitude: 0.04, frequency: 1.0, phase_deg: 0}\n"
        "    bucket: {type: hold}\n";
    const Scenario sc = testing::ParseScenario(
        testing::ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.6, 0.1, 1000, 1e-6, cmd,
                              "friction: true, damping: true",
                              "amplitude_deg: 20, frequency: 0.5"),
        m);
    const ExcavatorSystem sys(m, sc);
    return Simulate(sys);
  }();
  return res;
}

// The realistic set with every error zero (and IMUs everywhere, pressures on).
SensorConfig ErrorFree() {
  SensorConfig c;
  c.set = SensorSet::kRealistic;
  c.sample_rate = 100;
  c.joint_accel = false;
  c.realistic.stroke_rate = 100;
  for (bool& at : c.realistic.imu_at) at = true;
  c.realistic.imu_bandwidth_hz = 1e9;  // alpha = 1: no filtering
  c.realistic.pressures = true;
  c.realistic.pressure_range = 1e9;
  for (int i = 0; i < 3; ++i) c.areas.cap[i] = 1e-3, c.areas.rod[i] = 5e-4;
  return c;
}

// An industrial-MEMS-class set as in experiments/fair_*.yaml.
SensorConfig Industrial() {
  SensorConfig c = ErrorFree();
  RealisticSensorConfig& r = c.realistic;
  r.stroke_noise = 5e-5, r.stroke_resolution = 1e-5, r.stroke_bias_sigma = 2e-4;
  r.stroke_latency = 0.005;
  r.accel_bias_sigma = 0.03, r.accel_scale_sigma = 0.003, r.accel_noise_density = 1e-3;
  r.gyro_bias_sigma = 1e-3, r.gyro_noise_density = 2e-4, r.imu_bandwidth_hz = 40;
  r.swing_noise = 2e-4, r.swing_resolution = 1e-4;
  r.pressure_noise = 2e4, r.pressure_range = 4e7;
  return c;
}

TEST(RealisticSensors, WithoutErrorsTheyReadThePhysicalQuantitiesAndNothingElse) {
  const auto& truth = Truth().records;
  ASSERT_TRUE(Truth().ok) << Truth().failure;
  const auto s = SampleSensors(truth, 1000, ErrorFree(), 3);
  ASSERT_EQ(s.size(), (truth.size() + 9) / 10);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const TruthRecord& r = truth[10 * k];
    EXPECT_FALSE(s[k].has_joint_accel);
    EXPECT_FALSE(s[k].has_stroke_accel);
    EXPECT_FALSE(s[k].has_imu);  // no attitude: an IMU measures f and w only
    EXPECT_FALSE(s[k].has_swing_rates);
    EXPECT_EQ(s[k].swing.rate, 0.0);
    EXPECT_EQ(s[k].swing.angle, r.joints.swing);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(s[k].length[i], r.cylinders[i].length);
    for (int j = 0; j < kNumImuSlots; ++j) {
      ASSERT_TRUE(s[k].imus[j].present);
      // y += 1 (x - y) with alpha = 1: x up to one rounding.
      EXPECT_LT((s[k].imus[j].specific_force - r.imu[j].specific_force).norm(), 1e-12);
      EXPECT_LT((s[k].imus[j].angular_rate - r.imu[j].angular_rate).norm(), 1e-12);
    }
    // Kinematic drive: the force as one loaded chamber through the areas.
    for (int i = 0; i < 3; ++i) {
      const double f = r.cylinders[i].force;
      EXPECT_DOUBLE_EQ(s[k].pressure_cap[i] * 1e-3 - s[k].pressure_rod[i] * 5e-4, f);
    }
  }
}

TEST(RealisticSensors, LatencyDelaysAndTheStrokeClockHolds) {
  const auto& truth = Truth().records;
  SensorConfig c = ErrorFree();
  c.realistic.stroke_latency = 0.0025;  // 2.5 truth periods: interpolated
  c.realistic.stroke_rate = 50;         // every second sample holds the last reading
  const auto s = SampleSensors(truth, 1000, c, 3);
  for (std::size_t k = 4; k < s.size(); ++k) {
    const std::size_t tick = (k / 2) * 20;  // the last stroke reading, at truth index
    for (int i = 0; i < 3; ++i) {
      const double expect = 0.5 * (truth[tick - 3].cylinders[i].length +
                                   truth[tick - 2].cylinders[i].length);
      // Linear interpolation halfway between two records: exact up to rounding (1e-12 m).
      EXPECT_NEAR(s[k].length[i], expect, 1e-12) << k;
    }
  }
}

TEST(RealisticSensors, ErrorsAreDrawnPerCaseAndBandLimited) {
  const auto& truth = Truth().records;
  const SensorConfig c = Industrial();
  const auto a = SampleSensors(truth, 1000, c, 11), b = SampleSensors(truth, 1000, c, 11),
             d = SampleSensors(truth, 1000, c, 12);
  double diff_seed = 0, res = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(std::memcmp(&a[k].length, &b[k].length, sizeof a[k].length), 0);
    diff_seed += std::abs(a[k].imus[0].angular_rate.x() - d[k].imus[0].angular_rate.x());
    // Quantised strokes.
    for (int i = 0; i < 3; ++i) {
      res = std::max(res, std::abs(a[k].length[i] / 1e-5 - std::round(a[k].length[i] / 1e-5)));
    }
  }
  EXPECT_GT(diff_seed, 0.0);
  EXPECT_LT(res, 1e-6);
  // Gyro error of U over the run: a bias of order gyro_bias_sigma plus band-limited noise of
  // RMS N sqrt(pi/2 bw) = 2e-4 sqrt(62.8) = 1.6e-3 rad/s: the total stays within 6 sigma.
  for (std::size_t k = 0; k < a.size(); ++k) {
    const double e = a[k].imus[0].angular_rate.x() - truth[10 * k].imu[0].angular_rate.x();
    EXPECT_LT(std::abs(e), 6 * (1e-3 + 1.6e-3)) << k;
  }
}

// What a machine cannot measure: corrupting the truth's joint rates and accelerations (and
// the swing's) changes neither the realistic samples nor any estimate made from them.
TEST(RealisticSensors, CorruptingTheTruthsJointRatesAndAccelerationsChangesNoEstimate) {
  const auto& truth = Truth().records;
  std::vector<TruthRecord> bad = truth;
  for (std::size_t k = 0; k < bad.size(); ++k) {
    for (int j = 0; j < 5; ++j) {
      bad[k].joints.qdd[j] = 1e3 * std::sin(0.37 * static_cast<double>(k) + j);
      bad[k].joints.qd[j] = -7.0;
    }
    bad[k].joints.swing_rate = 3.0;
    bad[k].joints.swing_accel = NAN;
  }
  const SensorConfig c = Industrial();
  const auto good_s = SampleSensors(truth, 1000, c, 5), bad_s = SampleSensors(bad, 1000, c, 5);
  const ExcavatorKinematics kin(testing::BundledModel("paper_scale"));
  const std::pair<const char*, const char*> estimators[] = {
      {"cog", "{}"},
      {"zmp", "{accel_source: differentiate}"},
      {"sczmp", "{filter: {cutoff_hz: 10}}"},
      {"kalman_zmp", "{kalman: {use_imu: true, base_rocking: true, use_gyro_rates: true}}"}};
  for (const auto& [name, text] : estimators) {
    const EstimatorParams p = ReadParamsFor(name, ParseYamlString(text, "p.yaml").asMap(), 0.01);
    auto e1 = MakeEstimator(name, p, kin), e2 = MakeEstimator(name, p, kin);
    int valid = 0;
    for (std::size_t k = 0; k < good_s.size(); ++k) {
      const Estimate x = e1->update(good_s[k]), y = e2->update(bad_s[k]);
      ASSERT_EQ(std::memcmp(x.point.data(), y.point.data(), sizeof(double) * 2), 0)
          << name << " at sample " << k;
      EXPECT_EQ(x.warning, y.warning);
      valid += x.valid;
    }
    EXPECT_EQ(valid, static_cast<int>(good_s.size())) << name;
  }
  // The paper set does read them (the check above can fail).
  SensorConfig paper;
  paper.sample_rate = 100;
  EXPECT_NE(SampleSensors(truth, 1000, paper, 5)[3].joint_accel[0],
            SampleSensors(bad, 1000, paper, 5)[3].joint_accel[0]);
}

// The link gyros give the joint rates: q'_boom = -(w_B,y - w_S,y), q'_arm = -(w_A,y - w_B,y)
// (side-plane angles turn about -y, docs/notation.md), the relation kalman.use_gyro_rates uses.
TEST(RealisticSensors, LinkGyrosGiveTheJointRates) {
  const auto& truth = Truth().records;
  double worst = 0, largest = 0;
  for (const TruthRecord& r : truth) {
    const double wy[3] = {r.imu[1].angular_rate.y(), r.imu[2].angular_rate.y(),
                          r.imu[3].angular_rate.y()};
    for (int k = 0; k < 2; ++k) {
      worst = std::max(worst, std::abs(-(wy[k + 1] - wy[k]) - r.joints.qd[k]));
      largest = std::max(largest, std::abs(r.joints.qd[k]));
    }
  }
  EXPECT_GT(largest, 0.05);  // the joints do move
  // Two formulations of the same rigid-body kinematics (Simbody's bodies, its mobilizer
  // rates): rounding only.
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
}  // namespace tiplab
