// Cost of one Estimator::update (ns per sample) for every estimator, on the scale model with a
// noisy sinusoidal stream of 1000 samples (lengths and joint accelerations), plus the kinematic
// building blocks it is made of. Results: docs/performance.md, "Estimators".
#include <benchmark/benchmark.h>

#include <cmath>
#include <string>
#include <vector>

#include "estimation/error_scope.h"
#include "estimation/estimator_factory.h"
#include "estimation/mass_kinematics.h"
#include "estimation/stability_measures.h"
#include "sensors/noise.h"
#include "estimation/point_mass_zmp.h"
#include "model/model_loader.h"

namespace tiplab {
namespace {

struct Fixture {
  ExcavatorModel model = LoadModel(std::string(TIPLAB_SOURCE_DIR) + "/models/paper_scale.yaml");
  ExcavatorKinematics kin{model};
  std::vector<SensorSample> stream;
  // The same motion as the realistic sensor set delivers it: lengths, swing angle only, raw
  // IMUs on U, S, boom, arm (specific force ~ gravity, the links' gyro rates); no accelerations.
  std::vector<SensorSample> realistic;

  Fixture() {
    PortableRng rng(DeriveSeed(1, 0));
    for (int n = 0; n < 1000; ++n) {
      const double t = 0.01 * n;
      CylinderState c;
      for (int k = 0; k < 3; ++k) {
        const CylinderParams& p = model.cylinders[k];
        const double mid = 0.5 * (p.length_min + p.length_max), amp = 0.3 * p.stroke_range();
        const double w = 2 * M_PI * 0.8 * (1 + 0.15 * k);
        c.length[k] = mid + amp * std::sin(w * t + k);
        c.rate[k] = amp * w * std::cos(w * t + k);
        c.accel[k] = -amp * w * w * std::sin(w * t + k);
      }
      const auto s = kin.jointsFromCylinders(c);
      SensorSample smp;
      smp.time = t;
      for (int k = 0; k < 3; ++k) smp.length[k] = c.length[k] + rng.normal(0, 1e-4);
      smp.has_joint_accel = true;
      for (int k = 0; k < 3; ++k) smp.joint_accel[k] = s.value.qdd[k] + rng.normal(0, 2.0);
      smp.swing = SwingState{0.3 * std::sin(t), 0.3 * std::cos(t), -0.3 * std::sin(t)};
      stream.push_back(smp);
      SensorSample r = smp;
      r.has_joint_accel = false;
      r.has_swing_rates = false;
      const double wy[4] = {0.0, 0.0, -s.value.qd[0], -s.value.qd[0] - s.value.qd[1]};
      for (int k = 0; k < kNumImuSlots; ++k) {
        r.imus[k].present = true;
        r.imus[k].specific_force = Eigen::Vector3d(rng.normal(0, 0.01), 0, 9.80665);
        r.imus[k].angular_rate = Eigen::Vector3d(rng.normal(0, 0.002), wy[k], 0.3 * std::cos(t));
      }
      // Cap and rod pressures of the order that holds the scale model (30 / 10 bar, 0.5 bar noise).
      r.has_pressures = true;
      for (int k = 0; k < 3; ++k) {
        r.pressure_cap[k] = 3.0e6 + rng.normal(0, 5.0e4);
        r.pressure_rod[k] = 1.0e6 + rng.normal(0, 5.0e4);
      }
      realistic.push_back(r);
    }
  }
};

const Fixture& TheFixture() {
  static const Fixture f;
  return f;
}

// One update per iteration over `stream`, cycled; the estimator restarts at each wrap so every
// sample is seen in its stream's order.
void UpdateOver(benchmark::State& state, Estimator& est, const std::vector<SensorSample>& stream) {
  std::size_t i = 0;
  for (auto _ : state) {
    const Estimate e = est.update(stream[i]);
    benchmark::DoNotOptimize(e);
    if (++i == stream.size()) {
      i = 0;
      est.reset();
    }
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_Update(benchmark::State& state, std::string name, AccelSource source) {
  const Fixture& f = TheFixture();
  EstimatorParams p;
  p.accel_source = source;
  auto est = MakeEstimator(name, p, f.kin);
  UpdateOver(state, *est, f.stream);
}

// The realistic set's estimators (issue 11 aim: SCZMP under 1 us, the fused one under 5 us).
void BM_UpdateRealistic(benchmark::State& state, std::string name, bool fused) {
  const Fixture& f = TheFixture();
  EstimatorParams p;
  p.accel_source = AccelSource::kDifferentiate;
  p.kalman.use_gyro_rates = p.kalman.use_imu = p.kalman.base_rocking = fused;
  auto est = MakeEstimator(name, p, f.kin);
  UpdateOver(state, *est, f.realistic);
}
BENCHMARK_CAPTURE(BM_UpdateRealistic, sczmp, std::string("sczmp"), false);

// The load-sensing estimator on the realistic stream with its pressures: static (no
// accelerations) and with the measured motion and the wrench filter.
void BM_LoadSensing(benchmark::State& state, bool dynamics) {
  const Fixture& f = TheFixture();
  EstimatorParams p;
  p.load_sensing.dynamics = dynamics;
  p.load_sensing.filter_enabled = dynamics;
  auto est = MakeEstimator("load_sensing", p, f.kin);
  UpdateOver(state, *est, f.realistic);
}
BENCHMARK_CAPTURE(BM_LoadSensing, static, false);
BENCHMARK_CAPTURE(BM_LoadSensing, motion_filtered, true);
BENCHMARK_CAPTURE(BM_UpdateRealistic, kalman_zmp_fused, std::string("kalman_zmp"), true);

BENCHMARK_CAPTURE(BM_Update, cog, std::string("cog"), AccelSource::kDifferentiate);
BENCHMARK_CAPTURE(BM_Update, zmp_differentiate, std::string("zmp"), AccelSource::kDifferentiate);
BENCHMARK_CAPTURE(BM_Update, zmp_measured, std::string("zmp"), AccelSource::kMeasured);
BENCHMARK_CAPTURE(BM_Update, sczmp_differentiate, std::string("sczmp"),
                  AccelSource::kDifferentiate);
BENCHMARK_CAPTURE(BM_Update, sczmp_measured, std::string("sczmp"), AccelSource::kMeasured);
BENCHMARK_CAPTURE(BM_Update, kalman_zmp, std::string("kalman_zmp"), AccelSource::kMeasured);

// Building blocks.
void BM_JointsFromCylinders(benchmark::State& state) {
  const Fixture& f = TheFixture();
  CylinderState c;
  c.length = f.stream[10].length;
  for (auto _ : state) benchmark::DoNotOptimize(f.kin.jointsFromCylinders(c));
}
BENCHMARK(BM_JointsFromCylinders);

void BM_BodyMotions(benchmark::State& state) {
  const Fixture& f = TheFixture();
  CylinderState c;
  c.length = f.stream[10].length;
  const MechanismState s = f.kin.jointsFromCylinders(c).value;
  for (auto _ : state) benchmark::DoNotOptimize(f.kin.calcBodyMotions(s, f.stream[10].swing));
}
BENCHMARK(BM_BodyMotions);

void BM_MassKinematics(benchmark::State& state) {
  const Fixture& f = TheFixture();
  CylinderState c;
  c.length = f.stream[10].length;
  const MechanismState s = f.kin.jointsFromCylinders(c).value;
  MassKinematics mk(f.kin);
  MassMotion mm;
  for (auto _ : state) {
    mk.setPosture(s, f.stream[10].swing.angle);
    mk.motion(s, 0.1, 0.2, false, &mm);
    benchmark::DoNotOptimize(mm);
  }
}
BENCHMARK(BM_MassKinematics);

void BM_CompleteEstimate(benchmark::State& state) {
  const SupportRectangle r{0.1, 0.1};
  Estimate e;
  e.valid = true;
  e.point = Eigen::Vector2d(0.02, 0.01);
  const Eigen::Vector3d f(1, 2, -300);
  for (auto _ : state) {
    CompleteEstimate(r, 1.0, 0.1, f, 0.1, &e);
    benchmark::DoNotOptimize(e);
  }
}
BENCHMARK(BM_CompleteEstimate);

void BM_KinematicErrorScope(benchmark::State& state) {
  const Fixture& f = TheFixture();
  CylinderState c;
  c.length = f.stream[10].length;
  c.rate = Eigen::Vector3d(0.05, -0.03, 0.01);
  const Eigen::Vector3d amax(1, 1, 1), g(0, 0, -kStandardGravity);
  for (auto _ : state) {
    benchmark::DoNotOptimize(KinematicErrorScope(f.kin, c, f.stream[10].swing, amax, false, g));
  }
}
BENCHMARK(BM_KinematicErrorScope);

}  // namespace
}  // namespace tiplab

BENCHMARK_MAIN();
