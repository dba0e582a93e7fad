// Accuracy against the exact point-mass ZMP (with the links' I alpha) on a synthetic noisy
// stream: the scale model moving its three cylinders sinusoidally (peak stroke accelerations
// 0.7-0.8 m/s^2, inside the 1 m/s^2 spec), lengths with 0.1 mm noise, joint accelerations with
// Gaussian noise (the paper's disturbance). Fixed seeds: the numbers are reproducible.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "estimation/estimator_factory.h"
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

}  // namespace
}  // namespace tiplab
