// The load-sensing estimator against the Simbody ground truth (issue 12, "Tests"): a known
// payload held still on the hydraulic drive, realistic sensors. The load-sensing estimate equals
// the true CoP to a bound derived here from the pressure noise and the seal friction; the
// kinematic estimators (empty bucket in their model) are off by the payload moment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "../dynamics/dynamics_test_util.h"
#include "dynamics/simulate.h"
#include "estimation/estimator_factory.h"
#include "estimation/load_sensing_estimator.h"
#include "estimation/point_mass_zmp.h"
#include "sensors/sensor_model.h"

namespace tiplab {
namespace {

SensorConfig RealisticSensors(double pressure_noise) {
  // The fair protocol's values (experiments/fair_realistic.yaml).
  const std::string text =
      "set: realistic\nsample_rate: 100\n"
      "strokes: {noise: 2.0e-5, resolution: 1.0e-5, bias_sigma: 1.0e-4, latency: 0.005, "
      "sample_rate: 100}\n"
      "imus: {at: [undercarriage, upper, boom, arm], accel_bias_sigma: 0.02, "
      "accel_scale_sigma: 0.002, accel_noise_density: 6.0e-4, gyro_bias_sigma: 5.0e-4, "
      "gyro_noise_density: 1.5e-4, bandwidth_hz: 40}\n"
      "swing_encoder: {noise: 1.0e-4, resolution: 1.5e-4}\n"
      "pressures: {enabled: true, noise: " + testing::Num(pressure_noise) + ", range: 4.0e7}\n";
  return ReadSensorConfig(ParseYamlString(text, "sensors.yaml").asMap());
}

std::vector<Estimate> RunAll(Estimator& est, const std::vector<SensorSample>& samples) {
  std::vector<Estimate> out;
  for (const SensorSample& s : samples) out.push_back(est.update(s));
  return out;
}

TEST(LoadSensingVsTruth, StaticPayloadIsSensedAndTheKinematicEstimatorsMissItsMoment) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const double mp = 1.0, sigma_p = 5.0e4;  // payload [kg], pressure noise [Pa] (0.5 bar)
  std::string text = testing::ScenarioText("hydraulic", "[0.025, 0.035, 0.020]", 1.0, 1.0, 1000,
                                           1e-6);
  const std::string empty = "payload: {mass: 0, com: [0, 0, 0]}";
  text.replace(text.find(empty), empty.size(), "payload: {mass: 1.0, com: [0.52, 0.0, 0.07]}");
  const Scenario sc = testing::ParseScenario(text, m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  SensorConfig c = RealisticSensors(sigma_p);
  c.areas.hydraulic = true;
  const auto samples = SampleSensors(res.records, 1000, c, 7);
  const std::size_t stride = TruthStride(1000, c);
  const ExcavatorKinematics kin(m);  // the estimators' model: empty bucket

  const auto params = [](const std::string& name, const std::string& yaml) {
    return ReadParamsFor(name, ParseYamlString(yaml, "p.yaml").asMap(), 0.01);
  };
  const EstimatorParams ls_p = params("load_sensing", "load_sensing: {dynamics: static}");
  auto ls = MakeEstimator("load_sensing", ls_p, kin);
  const auto ls_est = RunAll(*ls, samples);

  // The bound. The estimate is linear in the cylinder forces: its sensitivity s_j = dx/dF_j by
  // a central difference in the cap pressure of cylinder j at the last sample (exact for a
  // linear map up to round-off). Each force is off by the pressure noise through the areas,
  // sigma_F = sigma_p sqrt(A_cap^2 + A_rod^2), and by the seal friction the truth has but a
  // static estimator cannot know the sign of: |F_f| <= F_c + c_v |v|, |v| below 1 mm/s here.
  // Per sample: |e| <= sum_j |s_j| (F_c + c_v v_max + 4 sigma_F) + kinematic allowance (the
  // stroke bias of 0.1 mm and the compliant tracks' tilt: 0.5 mm).
  double bound = 0.5e-3;
  // The mean over n samples: the friction part stays, the noise part shrinks to
  // 4 sqrt(sum (s_j sigma_F,j)^2 / n) (independent white noise per transducer).
  double mean_bound = 0.5e-3, noise_var = 0;
  {
    const SensorSample base = samples.back();
    for (int j = 0; j < 3; ++j) {
      const CylinderParams& cp = m.cylinders[j];
      const double dp = 1.0e4;
      SensorSample plus = base, minus = base;
      plus.pressure_cap[j] += dp;
      minus.pressure_cap[j] -= dp;
      auto e1 = MakeEstimator("load_sensing", ls_p, kin);
      auto e2 = MakeEstimator("load_sensing", ls_p, kin);
      const double sens = (e1->update(plus).point.x() - e2->update(minus).point.x()) /
                          (2 * dp * cp.area_cap());
      const double sigma_f = sigma_p * std::hypot(cp.area_cap(), cp.area_rod());
      const double friction = cp.friction_coulomb + cp.friction_viscous * 1e-3;
      bound += std::abs(sens) * (friction + 4 * sigma_f);
      mean_bound += std::abs(sens) * friction;
      noise_var += sens * sens * sigma_f * sigma_f;
      std::printf("cylinder %d: dx/dF %.3e m/N, friction %.2f N, sigma_F %.2f N\n", j, sens,
                  friction, sigma_f);
    }
  }
  double worst = 0, sq = 0, sum = 0;
  int n = 0;
  for (std::size_t k = 0; k < ls_est.size(); ++k) {
    const TruthRecord& r = res.records[k * stride];
    if (k + 1 < samples.size()) {
      // The strokes really are still: the friction bound's rate assumption holds.
      for (int j = 0; j < 3; ++j) ASSERT_LT(std::abs(r.cylinders[j].rate), 1e-3);
    }
    ASSERT_TRUE(ls_est[k].valid);
    const double e = ls_est[k].point.x() - r.cop_U.x();
    worst = std::max(worst, std::abs(e));
    sq += e * e;
    sum += e;
    ++n;
  }
  mean_bound += 4 * std::sqrt(noise_var / n);
  std::printf("load_sensing: worst |e_x| %.3f mm, RMS %.3f mm, bound %.3f mm\n", 1e3 * worst,
              1e3 * std::sqrt(sq / n), 1e3 * bound);
  EXPECT_LT(worst, bound);
  // The mean: a load-sensing estimate that missed the payload would be off by its moment
  // (12 mm, below), far above this bound (about 4 mm).
  std::printf("load_sensing: mean e_x %.3f mm, bound %.3f mm\n", 1e3 * sum / n,
              1e3 * mean_bound);
  EXPECT_LT(std::abs(sum / n), mean_bound);

  // The kinematic estimators: their model's CoG x_G; the truth CoP is the loaded machine's,
  // x_G + m_p (x_p - x_G) / (M + m_p), x_p the payload's x in U at the held pose.
  CylinderState cyl;
  for (int j = 0; j < 3; ++j) cyl.length[j] = m.cylinders[j].length_min + sc.initial_stroke[j];
  const auto pose = kin.jointsFromCylinders(cyl);
  ASSERT_TRUE(pose.ok());
  const double x_g = kin.calcCentreOfMass(pose.value, SwingState{}).x();
  const double x_p =
      m.swing.axis_x + kin.pointOnLink(Link::kBucket, PlanePoint(0.52, 0.07), pose.value).x();
  const double shift = mp * (x_p - x_g) / (m.totalMass() + mp);
  std::printf("payload moment: x_p %.4f m, x_G %.4f m, CoP shift %.3f mm\n", x_p, x_g,
              1e3 * shift);
  ASSERT_GT(shift, 0.01);
  // The mean check above can tell a sensed payload from a missed one.
  EXPECT_LT(mean_bound, 0.5 * shift);
  const EstimatorParams zmp_p =
      params("zmp", "differentiation: {method: savitzky_golay, window: 25, order: 2}");
  for (const auto& [name, p] : {std::make_pair("cog", EstimatorParams{}),
                                std::make_pair("zmp", zmp_p)}) {
    auto est = MakeEstimator(name, p, kin);
    const auto out = RunAll(*est, samples);
    // Mean of (truth - estimate) after 0.3 s (the differentiator's start-up), with its standard
    // error from the samples' spread; it must equal the payload moment within 3 standard errors
    // plus the kinematic allowance (0.5 mm) and 5 % (the truth's track compliance).
    double mean = 0, var = 0;
    int cnt = 0;
    for (std::size_t k = 30; k < out.size(); ++k, ++cnt) {
      mean += res.records[k * stride].cop_U.x() - out[k].point.x();
    }
    mean /= cnt;
    for (std::size_t k = 30; k < out.size(); ++k) {
      const double d = res.records[k * stride].cop_U.x() - out[k].point.x() - mean;
      var += d * d;
    }
    const double se = std::sqrt(var / (cnt - 1) / cnt);
    std::printf("%s: truth - estimate %.3f mm (se %.3f mm), payload moment %.3f mm\n", name,
                1e3 * mean, 1e3 * se, 1e3 * shift);
    EXPECT_NEAR(mean, shift, 3 * se + 0.5e-3 + 0.05 * shift) << name;
  }
}

// The dynamic terms: with no load on the attachment, in motion (kinematic drive, the truth's
// cylinder forces as pressures through the areas, exact joint accelerations), the inverse
// dynamics with the measured motion explains the cylinder forces: the sensed wrench is a small
// fraction of what the static inverse dynamics leaves (the attachment's own inertial forces).
TEST(LoadSensingVsTruth, InMotionTheDynamicTermsExplainTheCylinderForces) {
  const ExcavatorModel m = testing::BundledModel("paper_scale");
  const std::string cmd =
      "    boom: {type: sinusoid, amplitude: 0.075, frequency: 1.5, phase_deg: 0}\n"
      "    arm: {type: sinusoid, amplitude: 0.060, frequency: 1.5, phase_deg: 0}\n"
      "    bucket: {type: sinusoid, amplitude: 0.0125, frequency: 1.5, phase_deg: 0}\n";
  const Scenario sc = testing::ParseScenario(
      testing::ScenarioText("kinematic", "[0.020, 0.025, 0.020]", 1.5, 1.0, 1000, 1e-7, cmd), m);
  const ExcavatorSystem sys(m, sc);
  const SimulationResult res = Simulate(sys);
  ASSERT_TRUE(res.ok) << res.failure;
  SensorConfig c;
  c.sample_rate = 200;
  auto samples = SampleSensors(res.records, 1000, c, 1);
  const std::size_t stride = TruthStride(1000, c);
  for (std::size_t k = 0; k < samples.size(); ++k) {
    // The realistic set's reading of a drive without hydraulics, without noise.
    SensorSample& s = samples[k];
    s.has_pressures = true;
    for (int i = 0; i < 3; ++i) {
      const double f = res.records[k * stride].cylinders[i].force;
      s.pressure_cap[i] = f > 0 ? f / m.cylinders[i].area_cap() : 0.0;
      s.pressure_rod[i] = f < 0 ? -f / m.cylinders[i].area_rod() : 0.0;
    }
  }
  const ExcavatorKinematics kin(m);
  double sq[2] = {0, 0};
  int n = 0;
  for (int pass = 0; pass < 2; ++pass) {
    const std::string yaml = std::string("accel_source: measured\nrotational_inertia: true\n"
                                         "load_sensing: {friction: none, dynamics: ") +
                             (pass == 0 ? "motion" : "static") + "}";
    const EstimatorParams p =
        ReadParamsFor("load_sensing", ParseYamlString(yaml, "p.yaml").asMap(), 1.0 / 200);
    auto est = MakeEstimator("load_sensing", p, kin);
    const auto* ls = dynamic_cast<const LoadSensingEstimator*>(est.get());
    ASSERT_NE(ls, nullptr);
    n = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      ASSERT_TRUE(est->update(samples[k]).valid);
      if (samples[k].time < 0.1) continue;
      const PlanarWrench& w = ls->lastWrench();
      sq[pass] += w.fx * w.fx + w.fz * w.fz;
      ++n;
    }
  }
  const double rms_motion = std::sqrt(sq[0] / n), rms_static = std::sqrt(sq[1] / n);
  std::printf("sensed |F| with no load, RMS: %.3f N (motion), %.3f N (static); attachment "
              "weight %.1f N\n", rms_motion, rms_static,
              kStandardGravity * (m.boom.mass + m.arm.mass + m.bucket.mass + m.rocker.mass +
                                  m.link.mass));
  // The static inverse dynamics leaves the attachment's inertial force (here above 1 N); the
  // dynamic terms remove at least 80 % of it (what stays: the base's rocking, which the
  // estimator's fixed base does not model).
  ASSERT_GT(rms_static, 1.0);
  EXPECT_LT(rms_motion, 0.2 * rms_static);
}

}  // namespace
}  // namespace tiplab
