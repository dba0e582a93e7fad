#include <gtest/gtest.h>

#include <cstring>
#include <thread>

#include "estimation/estimator_factory.h"
#include "sample_stream.h"

namespace tiplab {
namespace {

using testing_support::MakeNoisyStream;
using testing_support::StreamPoint;

std::vector<Estimate> RunStream(Estimator& est, const std::vector<StreamPoint>& stream) {
  std::vector<Estimate> out;
  out.reserve(stream.size());
  for (const auto& p : stream) out.push_back(est.update(p.sample));
  return out;
}

bool BitwiseEqual(const std::vector<Estimate>& a, const std::vector<Estimate>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double va[6] = {a[i].point.x(), a[i].point.y(), a[i].margins.front,
                          a[i].margins.right, a[i].normalized_margin, a[i].fasm};
    const double vb[6] = {b[i].point.x(), b[i].point.y(), b[i].margins.front,
                          b[i].margins.right, b[i].normalized_margin, b[i].fasm};
    if (std::memcmp(va, vb, sizeof va) != 0 || a[i].warning != b[i].warning ||
        a[i].valid != b[i].valid) {
      return false;
    }
  }
  return true;
}

// One thread runs both streams one after the other; two threads run one each on their own
// estimator instances (separate kinematics copies): the outputs must be bitwise identical.
TEST(Determinism, OneThreadAndTwoThreadsGiveBitwiseIdenticalEstimates) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  testing_support::StreamConfig cfg;
  cfg.samples = 400;
  const auto traj = testing_support::StrokeTrajectory::For(model, 0.3, 0.8);
  cfg.seed = DeriveSeed(2026, 0);
  const auto stream_a = MakeNoisyStream(kin, traj, cfg);
  cfg.seed = DeriveSeed(2026, 1);
  const auto stream_b = MakeNoisyStream(kin, traj, cfg);
  ASSERT_EQ(stream_a.size(), 400u);
  for (const auto& name : EstimatorNames()) {
    EstimatorParams p;
    p.accel_source = AccelSource::kMeasured;
    std::vector<Estimate> serial_a, serial_b, par_a, par_b;
    {
      auto e1 = MakeEstimator(name, p, kin);
      serial_a = RunStream(*e1, stream_a);
      auto e2 = MakeEstimator(name, p, kin);
      serial_b = RunStream(*e2, stream_b);
    }
    {
      auto e1 = MakeEstimator(name, p, kin);
      auto e2 = MakeEstimator(name, p, kin);
      std::thread t1([&] { par_a = RunStream(*e1, stream_a); });
      std::thread t2([&] { par_b = RunStream(*e2, stream_b); });
      t1.join();
      t2.join();
    }
    EXPECT_TRUE(BitwiseEqual(serial_a, par_a)) << name;
    EXPECT_TRUE(BitwiseEqual(serial_b, par_b)) << name;
    EXPECT_FALSE(BitwiseEqual(serial_a, serial_b)) << name;  // the streams do differ
  }
}

// reset() really forgets: a second run after reset repeats the first bit for bit.
TEST(Determinism, ResetRepeatsTheFirstRun) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  testing_support::StreamConfig cfg;
  const auto stream = MakeNoisyStream(
      kin, testing_support::StrokeTrajectory::For(model, 0.3, 0.8), cfg);
  for (const auto& name : EstimatorNames()) {
    auto e = MakeEstimator(name, EstimatorParams{}, kin);
    const auto first = RunStream(*e, stream);
    e->reset();
    EXPECT_TRUE(BitwiseEqual(first, RunStream(*e, stream))) << name;
  }
}

}  // namespace
}  // namespace tiplab
