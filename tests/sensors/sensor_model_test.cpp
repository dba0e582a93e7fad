// The sensor model against the ground truth it samples.
#include "sensors/sensor_model.h"

#include <gtest/gtest.h>

#include <cmath>

#include "../dynamics/dynamics_test_util.h"
#include "dynamics/simulate.h"

namespace tiplab {
namespace {

// One short recorded truth shared by the tests (kinematic drive, 0.4 s at 1 kHz).
const SimulationResult& Truth() {
  static const SimulationResult res = [] {
    const ExcavatorModel m = testing::BundledModel("paper_scale");
    const std::string cmd =
        "    boom: {type: sinusoid, amplitude: 0.05, frequency: 1.0, phase_deg: 0}\n"
        "    arm: {type: sinusoid, amplitude: 0.04, frequency: 1.0, phase_deg: 0}\n"
        "    bucket: {type: hold}\n";
    const Scenario sc = testing::ParseScenario(
        testing::ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.4, 0.1, 1000, 1e-6, cmd), m);
    const ExcavatorSystem sys(m, sc);
    return Simulate(sys);
  }();
  return res;
}

SensorConfig Exact(double rate) {
  SensorConfig c;
  c.sample_rate = rate;
  return c;
}

TEST(SensorModel, SamplesEveryStrideOfTheTruthExactlyWithoutNoise) {
  const auto& truth = Truth().records;
  const auto s = SampleSensors(truth, 1000, Exact(100), 1);
  ASSERT_EQ(s.size(), (truth.size() + 9) / 10);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].time, truth[10 * k].t);
    for (int i = 0; i < 3; ++i) {
      EXPECT_EQ(s[k].length[i], truth[10 * k].cylinders[i].length);
      EXPECT_EQ(s[k].joint_accel[i], truth[10 * k].joints.qdd[i]);
    }
  }
  EXPECT_THROW(SampleSensors(truth, 1000, Exact(300), 1), std::invalid_argument);
}

TEST(SensorModel, NoiseHasItsSigmaBiasAndResolution) {
  const auto& truth = Truth().records;
  SensorConfig c = Exact(1000);
  c.stroke_noise = 1e-4;
  c.stroke_bias = Eigen::Vector3d(2e-4, 0, -1e-4);
  c.joint_accel_noise = 2.0;
  const auto s = SampleSensors(truth, 1000, c, 42);
  for (int i = 0; i < 3; ++i) {
    double sum = 0, sq = 0, asq = 0;
    for (std::size_t k = 0; k < s.size(); ++k) {
      const double e = s[k].length[i] - truth[k].cylinders[i].length - c.stroke_bias[i];
      sum += e, sq += e * e;
      const double a = s[k].joint_accel[i] - truth[k].joints.qdd[i];
      asq += a * a;
    }
    const double n = static_cast<double>(s.size());
    // About 400 draws: the sample sigma is within 15 % of the true one (3.5 standard errors),
    // the mean within 4 sigma / sqrt(n).
    EXPECT_NEAR(std::sqrt(sq / n), 1e-4, 1.5e-5) << i;
    EXPECT_NEAR(sum / n, 0.0, 4e-4 / std::sqrt(n)) << i;
    EXPECT_NEAR(std::sqrt(asq / n), 2.0, 0.3) << i;
  }
  SensorConfig q = Exact(1000);
  q.stroke_resolution = 1e-4;
  for (const SensorSample& x : SampleSensors(truth, 1000, q, 1)) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(x.length[i] / 1e-4, std::round(x.length[i] / 1e-4), 1e-6);
    }
  }
}

TEST(SensorModel, SeedsAreReproducibleAndChannelsIndependent) {
  const auto& truth = Truth().records;
  SensorConfig c = Exact(100);
  c.stroke_noise = 1e-4;
  const auto a = SampleSensors(truth, 1000, c, 7);
  const auto b = SampleSensors(truth, 1000, c, 7);
  const auto d = SampleSensors(truth, 1000, c, 8);
  SensorConfig with_imu = c;
  with_imu.imu = true;
  with_imu.imu_angle_noise = 1e-3;
  const auto e = SampleSensors(truth, 1000, with_imu, 7);
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].length, b[k].length);  // bitwise
    EXPECT_NE(a[k].length[0], d[k].length[0]);
    EXPECT_EQ(a[k].length, e[k].length);  // adding the IMU leaves the lengths' noise alone
    EXPECT_TRUE(e[k].has_imu);
    EXPECT_NEAR(e[k].imu.pitch, truth[10 * k].pitch, 6e-3);
  }
}

// Encoders: exact angles turned into lengths through the machine's model give back the
// lengths measured between Simbody's pins (two formulations of the geometry; 1e-9 m).
TEST(SensorModel, EncodersReproduceTheCylinderLengths) {
  const auto& truth = Truth().records;
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const ExcavatorKinematics kin(m);
  SensorConfig c = Exact(100);
  c.encoders = true;
  const auto s = SampleSensors(truth, 1000, c, 1, &kin);
  for (std::size_t k = 0; k < s.size(); ++k) {
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(s[k].length[i], truth[10 * k].cylinders[i].length, 1e-9) << k << " " << i;
    }
  }
  EXPECT_THROW(SampleSensors(truth, 1000, c, 1, nullptr), std::invalid_argument);
}

// The upper-structure IMU on a swinging machine: its gyro yaw rate is the swing rate plus the
// base's yaw rate (the swing's reaction turns the undercarriage on its regularised friction), and
// its roll and pitch are the base's turned by the swing angle (small angles).
TEST(SensorModel, UpperImuSeesTheSwing) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const Scenario sc = testing::ParseScenario(
      testing::ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 0.6, 0.2, 1000, 1e-7, "",
                            "friction: true, damping: true", "amplitude_deg: 10, frequency: 1.0"),
      m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  SensorConfig c = Exact(100);
  c.imu = true;
  c.upper_imu = true;
  const auto s = SampleSensors(res.records, 1000, c, 3);
  double max_rate = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const TruthRecord& r = res.records[10 * k];
    ASSERT_TRUE(s[k].has_upper_imu);
    // Tilts below 0.01 rad couple the rates at 1e-4 of them.
    EXPECT_NEAR(s[k].upper_yaw_rate, r.joints.swing_rate + r.yaw_rate, 1e-4) << r.t;
    const double psi = r.joints.swing;
    // Small-angle composition of the base's tilt with the swing (angles below 0.01 rad: the
    // neglected second-order terms stay below 1e-4 rad).
    EXPECT_NEAR(s[k].upper_imu.roll, r.roll * std::cos(psi) + r.pitch * std::sin(psi), 1e-4) << r.t;
    EXPECT_NEAR(s[k].upper_imu.pitch, -r.roll * std::sin(psi) + r.pitch * std::cos(psi), 1e-4) << r.t;
    max_rate = std::max(max_rate, std::abs(s[k].upper_yaw_rate));
  }
  EXPECT_GT(max_rate, 0.5);  // it did swing (2 pi f A = 1.1 rad/s peak)
}

}  // namespace
}  // namespace tiplab
