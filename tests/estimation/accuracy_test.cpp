// Accuracy against the exact point-mass ZMP (with the links' I alpha) on a synthetic noisy
// stream: the scale model moving its three cylinders sinusoidally (peak stroke accelerations
// 0.7-0.8 m/s^2, inside the 1 m/s^2 spec), lengths with 0.1 mm noise, joint accelerations with
// Gaussian noise (the paper's disturbance). Fixed seeds: the numbers are reproducible.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "estimation/estimator_factory.h"
#include "estimation/stability_measures.h"
#include "sample_stream.h"

namespace tiplab {
namespace {

std::map<std::string, double> RmsErrors(double joint_accel_sigma, std::uint64_t seed) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  testing_support::StreamConfig cfg;
  cfg.samples = 600;
  cfg.joint_accel_sigma = joint_accel_sigma;
  cfg.seed = seed;
  const auto stream = testing_support::MakeNoisyStream(
      kin, testing_support::StrokeTrajectory::For(model, 0.35, 0.8), cfg);
  std::map<std::string, double> rms;
  for (const auto& name : EstimatorNames()) {
    EstimatorParams p;
    p.accel_source = AccelSource::kMeasured;
    p.kalman.joint_accel_sigma = joint_accel_sigma;
    auto est = MakeEstimator(name, p, kin);
    double sum = 0;
    int n = 0;
    for (std::size_t i = 0; i < stream.size(); ++i) {
      const Estimate e = est->update(stream[i].sample);
      if (i < 50) continue;  // start-up transient of the filters
      sum += (e.point - stream[i].true_zmp).squaredNorm();
      ++n;
    }
    rms[name] = std::sqrt(sum / n);
  }
  return rms;
}

TEST(Accuracy, KalmanZmpBeatsSczmpZmpAndCog) {
  for (double sigma : {0.3, 2.0}) {
    for (std::uint64_t seed : {DeriveSeed(99, 0), DeriveSeed(99, 1)}) {
      const auto rms = RmsErrors(sigma, seed);
      // Seen at sigma 2 rad/s^2: cog 18 mm, zmp 4.0, sczmp 4.9, kalman 2.3 mm; at 0.3: zmp 2.6,
      // sczmp 4.9, kalman 0.5 mm.
      EXPECT_LT(rms.at("kalman_zmp"), 0.7 * rms.at("sczmp")) << sigma;
      EXPECT_LT(rms.at("kalman_zmp"), 0.7 * rms.at("zmp")) << sigma;
      EXPECT_LT(rms.at("sczmp"), 0.5 * rms.at("cog")) << sigma;
    }
  }
}

// Warning lead time: the threshold is set so that the exact ZMP crosses it several times; at each
// crossing (onset of the true warning) the estimator's first warning within +-0.3 s is found and
// lead = t_true - t_estimator (positive: earlier). SCZMP's low-pass makes it late (seen: -24 to
// -30 ms); the Kalman ZMP is about on time (seen: -16 to +6 ms).
TEST(Accuracy, KalmanZmpWarnsEarlierThanSczmp) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  const SupportRectangle support = SupportOf(model);
  for (int seed = 0; seed < 3; ++seed) {
    testing_support::StreamConfig cfg;
    cfg.samples = 600;
    cfg.seed = DeriveSeed(5, static_cast<std::uint64_t>(seed));
    const auto stream = testing_support::MakeNoisyStream(
        kin, testing_support::StrokeTrajectory::For(model, 0.35, 0.8), cfg);
    double lowest = 1;
    for (const auto& p : stream) lowest = std::min(lowest, NormalizedMargin(support, p.true_zmp));
    const double threshold = lowest + 0.2 * (1 - lowest);
    std::map<std::string, double> mean_lead;
    for (const std::string name : {"sczmp", "kalman_zmp"}) {
      EstimatorParams p;
      p.accel_source = AccelSource::kMeasured;
      p.warning.threshold = threshold;
      auto est = MakeEstimator(name, p, kin);
      std::vector<Estimate> out;
      for (const auto& s : stream) out.push_back(est->update(s.sample));
      double lead = 0;
      int events = 0;
      bool was = true;
      for (std::size_t i = 50; i < stream.size(); ++i) {
        const bool now = NormalizedMargin(support, stream[i].true_zmp) < threshold;
        if (now && !was) {
          const std::size_t j0 = i - 30, j1 = std::min(stream.size(), i + 30);
          std::size_t j = j0;
          while (j < j1 && !out[j].warning) ++j;
          ASSERT_LT(j, j1) << name << ": missed the warning at t = " << stream[i].sample.time;
          lead += stream[i].sample.time - stream[j].sample.time;
          ++events;
        }
        was = now;
      }
      ASSERT_GE(events, 3) << name;
      mean_lead[name] = lead / events;
    }
    EXPECT_GT(mean_lead["kalman_zmp"], mean_lead["sczmp"] + 0.01) << "seed " << seed;
  }
}

}  // namespace
}  // namespace tiplab
