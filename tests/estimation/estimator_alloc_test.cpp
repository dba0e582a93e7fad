// No heap allocation in Estimator::update: this executable replaces the global operator new
// and counts calls while the estimators run (its own test binary, so the override touches no
// other test).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "estimation/estimator_factory.h"
#include "sample_stream.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
// GCC (-O1, sanitizer build) cannot see that these replace the global pair together with the
// operator new above, and warns that free() meets memory from operator new.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop

namespace tiplab {
namespace {

TEST(EstimatorAllocation, UpdateNeverAllocates) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  testing_support::StreamConfig cfg;
  const auto stream = testing_support::MakeNoisyStream(
      kin, testing_support::StrokeTrajectory::For(model, 0.3, 0.8), cfg);
  ASSERT_FALSE(stream.empty());
  // The counter works (a control allocation is seen; the volatile store keeps the compiler from
  // eliding the new/delete pair).
  static int* volatile control = nullptr;
  const long before_control = g_allocations.load();
  control = new int(3);
  delete control;
  EXPECT_EQ(g_allocations.load() - before_control, 1);
  for (const auto& name : EstimatorNames()) {
    for (AccelSource src : {AccelSource::kDifferentiate, AccelSource::kMeasured}) {
      EstimatorParams p;
      p.accel_source = src;
      p.rotational_inertia = true;
      p.kalman.use_imu = true;
      auto est = MakeEstimator(name, p, kin);
      const long before = g_allocations.load();
      double sink = 0;
      long valid = 0;
      for (const auto& s : stream) {
        const Estimate e = est->update(s.sample);
        sink += e.point.x();
        valid += e.valid ? 1 : 0;
      }
      est->reset();
      sink += est->update(stream.front().sample).point.x();
      EXPECT_EQ(g_allocations.load() - before, 0) << name << " " << AccelSourceName(src);
      // The valid path was the one measured.
      EXPECT_GT(valid, static_cast<long>(stream.size() / 2)) << name;
      EXPECT_TRUE(std::isfinite(sink));
    }
  }
}

// The counter sees allocations inside update: lengths the mechanism cannot take make the
// kinematics build its error message (KinResult::reason, src/kinematics). Documented limitation:
// only the failure path allocates.
TEST(EstimatorAllocation, FailurePathAllocatesInTheKinematicsMessage) {
  const ExcavatorModel model = LoadModel(testing_support::ModelPaths()[0]);
  const ExcavatorKinematics kin(model);
  auto est = MakeEstimator("cog", EstimatorParams{}, kin);
  SensorSample s;
  s.length = Eigen::Vector3d(10.0, 10.0, 10.0);
  const long before = g_allocations.load();
  EXPECT_FALSE(est->update(s).valid);
  EXPECT_GT(g_allocations.load() - before, 0);
}

}  // namespace
}  // namespace tiplab
