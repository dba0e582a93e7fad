// The frame fix (docs/notation.md, W vs G): on a slope the IMU sees gravity, not the ground
// plane, so an estimator that tilts gravity by the IMU sees the slope and one that assumes a
// level base does not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../dynamics/dynamics_test_util.h"
#include "dynamics/simulate.h"
#include "estimation/estimator_factory.h"
#include "sensors/sensor_model.h"

namespace tiplab {
namespace {

// The machine on a plane pitched by slope_deg (positive: facing downhill), holding its posture
// or in the gentle motion of estimators_vs_truth_test.cpp.
SimulationResult Simulated(double slope_deg, bool moving, double duration) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const std::string cmd =
      moving ? "    boom: {type: sinusoid, amplitude: 0.075, frequency: 1.0, phase_deg: 0}\n"
               "    arm: {type: sinusoid, amplitude: 0.060, frequency: 1.0, phase_deg: 0}\n"
               "    bucket: {type: sinusoid, amplitude: 0.0125, frequency: 1.0, phase_deg: 0}\n"
             : "";
  std::string text =
      testing::ScenarioText("kinematic", "[0.020, 0.025, 0.020]", duration, 1.0, 1000, 1e-7, cmd);
  const std::string level = "slope_pitch_deg: 0,";
  text.replace(text.find(level), level.size(), "slope_pitch_deg: " + std::to_string(slope_deg) + ",");
  const Scenario sc = testing::ParseScenario(text, m);
  EXPECT_NEAR(sc.slope_pitch, slope_deg * M_PI / 180, 1e-12);
  const ExcavatorSystem sys(m, sc);
  return Simulate(sys);
}

// Facing uphill: the gentle motion tips the machine over when it faces 10 deg downhill.
constexpr double kSlopeDeg = -10.0;

const SimulationResult& SlopeTruth() {
  static const SimulationResult res = Simulated(kSlopeDeg, true, 2.0);
  return res;
}

double RmseX(const std::vector<TruthRecord>& truth, std::size_t stride,
             const std::vector<Estimate>& est) {
  double sq = 0;
  int n = 0;
  for (std::size_t k = 0; k < est.size(); ++k) {
    const TruthRecord& r = truth[k * stride];
    if (r.t < 0.1) continue;  // after the differentiators' start-up
    const double e = est[k].point.x() - r.cop_U.x();
    sq += e * e;
    ++n;
  }
  return std::sqrt(sq / n);
}

double Score(const std::string& name, const std::string& params,
             const std::vector<SensorSample>& samples) {
  const ExcavatorKinematics kin(testing::BundledModel("paper_scale"));
  auto est = MakeEstimator(name, ReadParamsFor(name, ParseYamlString(params, "p.yaml").asMap(), 0.01),
                           kin);
  std::vector<Estimate> out;
  for (const SensorSample& s : samples) out.push_back(est->update(s));
  return RmseX(SlopeTruth().records, 10, out);
}

// At the start (the machine settled on the slope) the IMU truth is the slope composed with U's
// small tilt on its plane, and U's accelerometer reads gravity tilted by the slope.
TEST(SlopeFrame, TheImuTruthSeesTheSlope) {
  const SimulationResult res = Simulated(10.0, false, 0.1);
  ASSERT_TRUE(res.ok) << res.failure;
  const TruthRecord& r = res.records.back();
  const ImuTruth& u = r.imu[static_cast<int>(ImuSite::kUndercarriage)];
  const double slope = 10.0 * M_PI / 180;
  // Rotations about y compose by adding their angles; the roll and yaw on the plane are below
  // 1e-6 rad here, so the composition holds to 1e-6 rad.
  EXPECT_LT(std::abs(r.roll) + std::abs(r.yaw), 1e-6);
  EXPECT_NEAR(u.pitch, slope + r.pitch, 1e-6);
  // f_U = R_UW (a - g) = R_UG a_G + R_UW (0, 0, g): the truth's acceleration of U's mass centre
  // (in G) turned into U by the plane-relative attitude, plus gravity as the IMU attitude says;
  // the same vector the IMU truth computes in one step from Simbody's rotation: rounding only.
  const double g = 9.80665;
  const Eigen::Matrix3d r_gu = (Eigen::AngleAxisd(r.yaw, Eigen::Vector3d::UnitZ()) *
                                Eigen::AngleAxisd(r.pitch, Eigen::Vector3d::UnitY()) *
                                Eigen::AngleAxisd(r.roll, Eigen::Vector3d::UnitX())).matrix();
  const Eigen::Vector3d up_u(-std::sin(u.pitch), std::sin(u.roll) * std::cos(u.pitch),
                             std::cos(u.roll) * std::cos(u.pitch));
  const Eigen::Vector3d f = r_gu.transpose() * r.com_acc_G[0] + g * up_u;
  EXPECT_LT((u.specific_force - f).norm(), 1e-9) << u.specific_force.transpose() << " / "
                                                 << f.transpose();
  // The machine's own tilt on its ground stays small (the plane-relative attitude).
  EXPECT_LT(std::abs(r.pitch), 0.02);
}

// The estimator that tilts gravity by the IMU beats the same one with a level base, with the
// paper's attitude-reporting IMU and with the realistic set's raw MEMS IMU (attitude from its
// accelerometer through the complementary filter).
TEST(SlopeFrame, TheImuAidedEstimatorBeatsThePlainOneOnASlope) {
  const SimulationResult& res = SlopeTruth();
  ASSERT_TRUE(res.ok) << res.failure;
  ASSERT_LT(res.tipover_time, 0.0);
  SensorConfig paper;
  paper.sample_rate = 100;
  paper.joint_accel_noise = 2.0;
  paper.imu = true;
  paper.imu_angle_noise = 0.002;
  paper.imu_rate_noise = 0.01;
  const auto ps = SampleSensors(res.records, 1000, paper, 7);
  const double plain = Score("kalman_zmp", "{}", ps);
  const double imu = Score("kalman_zmp", "{kalman: {use_imu: true}}", ps);
  const double sczmp = Score("sczmp", "{accel_source: measured}", ps);

  SensorConfig real;
  real.set = SensorSet::kRealistic;
  real.sample_rate = 100;
  real.joint_accel = false;
  RealisticSensorConfig& r = real.realistic;
  r.stroke_noise = 5e-5, r.stroke_resolution = 1e-5, r.stroke_bias_sigma = 2e-4;
  r.stroke_latency = 0.005, r.stroke_rate = 100;
  for (bool& at : r.imu_at) at = true;
  r.accel_bias_sigma = 0.03, r.accel_scale_sigma = 0.003, r.accel_noise_density = 1e-3;
  r.gyro_bias_sigma = 1e-3, r.gyro_noise_density = 2e-4, r.imu_bandwidth_hz = 40;
  const auto rs = SampleSensors(res.records, 1000, real, 7);
  const std::string kf = "{differentiation: {method: savitzky_golay, window: 11, order: 2}, ";
  const double r_plain = Score("kalman_zmp", kf + "kalman: {use_gyro_rates: true}}", rs);
  const double r_imu =
      Score("kalman_zmp", kf + "kalman: {use_gyro_rates: true, use_imu: true}}", rs);
  std::printf("10 deg slope (uphill), RMSE x against the true CoP [mm]: paper set: sczmp %.1f, kalman "
              "%.1f, kalman+imu %.1f; realistic set: kalman %.1f, kalman+imu %.1f\n",
              1e3 * sczmp, 1e3 * plain, 1e3 * imu, 1e3 * r_plain, 1e3 * r_imu);
  // The slope moves the true CoP downhill (rearwards) by about h tan(10 deg); a level-base estimator keeps
  // that error, the IMU-aided one removes most of it: at least halved.
  EXPECT_LT(imu, 0.5 * plain);
  EXPECT_LT(imu, 0.5 * sczmp);
  EXPECT_LT(r_imu, 0.5 * r_plain);
}

}  // namespace
}  // namespace tiplab
