// The `realistic` sensor set (sensor_model.h): what a machine carries, from the truth's physical
// quantities only (cylinder lengths, the swing angle, each IMU body's specific force and angular
// rate, the cylinder forces or chamber pressures). It never reads the truth's joint rates or
// accelerations (joints.qd, joints.qdd, swing_rate, swing_accel): a test corrupts those and
// checks that the samples do not change (tests/sensors/realistic_sensors_test.cpp).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sensors/noise.h"
#include "sensors/sensor_model.h"

namespace tiplab {
namespace {

// Noise streams, one per channel (DeriveSeed(seed, channel)); the paper set uses 0-17.
constexpr std::uint64_t kStrokeNoise = 100;  // + cylinder 0..2
constexpr std::uint64_t kStrokeBias = 103;   // + cylinder
constexpr std::uint64_t kSwing = 106;
constexpr std::uint64_t kPressure = 107;     // + 0..5 (cap 0-2, rod 3-5)
constexpr std::uint64_t kImuBase = 120;      // + 20 * slot + channel (see ImuErrors)

double Quantise(double x, double step) { return step > 0 ? std::round(x / step) * step : x; }

// One IMU's errors: per-case bias and scale, white noise at the truth rate, a first-order
// low-pass y' = 2 pi bw (x - y) discretised exactly at the truth's period.
class ImuChannel {
 public:
  ImuChannel(const RealisticSensorConfig& c, double truth_rate, std::uint64_t seed, int slot) {
    const std::uint64_t base = kImuBase + 20 * static_cast<std::uint64_t>(slot);
    PortableRng draw(DeriveSeed(seed, base + 19));
    for (int a = 0; a < 3; ++a) {
      accel_bias_[a] = c.accel_bias_sigma * draw.standardNormal();
      accel_scale_[a] = 1.0 + c.accel_scale_sigma * draw.standardNormal();
      gyro_bias_[a] = c.gyro_bias_sigma * draw.standardNormal();
    }
    for (int ch = 0; ch < 6; ++ch) noise_.emplace_back(DeriveSeed(seed, base + ch));
    // A white sequence of variance N^2 fs/2 at rate fs has the one-sided density N.
    accel_sigma_ = c.accel_noise_density * std::sqrt(0.5 * truth_rate);
    gyro_sigma_ = c.gyro_noise_density * std::sqrt(0.5 * truth_rate);
    alpha_ = 1.0 - std::exp(-2.0 * M_PI * c.imu_bandwidth_hz / truth_rate);
  }

  // Advances by one truth record.
  void step(const ImuTruth& t) {
    Eigen::Vector3d f, w;
    for (int a = 0; a < 3; ++a) {
      f[a] = accel_scale_[a] * t.specific_force[a] + accel_bias_[a];
      w[a] = t.angular_rate[a] + gyro_bias_[a];
    }
    if (!started_) {
      // Powered long before t = 0: the filter starts settled on the error-free reading.
      f_ = f, w_ = w, started_ = true;
    }
    for (int a = 0; a < 3; ++a) {
      f[a] += accel_sigma_ * noise_[a].standardNormal();
      w[a] += gyro_sigma_ * noise_[3 + a].standardNormal();
    }
    f_ += alpha_ * (f - f_);
    w_ += alpha_ * (w - w_);
  }
  RawImuSample read() const { return RawImuSample{true, f_, w_}; }

 private:
  double accel_bias_[3], accel_scale_[3], gyro_bias_[3];
  std::vector<PortableRng> noise_;
  double accel_sigma_ = 0, gyro_sigma_ = 0, alpha_ = 1;
  bool started_ = false;
  Eigen::Vector3d f_ = Eigen::Vector3d::Zero(), w_ = Eigen::Vector3d::Zero();
};

// Cylinder length i at time t by linear interpolation of the records (held before t = 0).
double LengthAt(const std::vector<TruthRecord>& truth, double truth_rate, int i, double t) {
  const double x = std::max(0.0, (t - truth.front().t) * truth_rate);
  const std::size_t k = std::min(static_cast<std::size_t>(x), truth.size() - 1);
  if (k + 1 >= truth.size()) return truth.back().cylinders[i].length;
  const double u = x - static_cast<double>(k);
  return (1 - u) * truth[k].cylinders[i].length + u * truth[k + 1].cylinders[i].length;
}

}  // namespace

std::vector<SensorSample> SampleRealisticSensors(const std::vector<TruthRecord>& truth,
                                                 double truth_rate, const SensorConfig& c,
                                                 std::uint64_t seed) {
  const RealisticSensorConfig& rc = c.realistic;
  const std::size_t stride = TruthStride(truth_rate, c);
  SensorConfig stroke_clock = c;
  stroke_clock.sample_rate = rc.stroke_rate;
  const std::size_t stroke_stride = TruthStride(truth_rate, stroke_clock);
  if (rc.pressures && !c.areas.hydraulic) {
    for (int i = 0; i < 3; ++i) {
      if (!(c.areas.cap[i] > 0 && c.areas.rod[i] > 0)) {
        throw std::invalid_argument("pressure transducers need the truth's cylinder areas");
      }
    }
  }
  std::vector<PortableRng> stroke_noise, pressure_noise;
  double stroke_bias[3];
  for (int i = 0; i < 3; ++i) {
    stroke_noise.emplace_back(DeriveSeed(seed, kStrokeNoise + i));
    stroke_bias[i] = rc.stroke_bias_sigma * PortableRng(DeriveSeed(seed, kStrokeBias + i)).standardNormal();
  }
  for (int i = 0; i < 6; ++i) pressure_noise.emplace_back(DeriveSeed(seed, kPressure + i));
  PortableRng swing_noise(DeriveSeed(seed, kSwing));
  std::vector<ImuChannel> imus;
  for (int k = 0; k < kNumImuSlots; ++k) imus.emplace_back(rc, truth_rate, seed, k);

  std::vector<SensorSample> out;
  out.reserve(truth.size() / stride + 1);
  Eigen::Vector3d held_length = Eigen::Vector3d::Zero();
  for (std::size_t j = 0; j < truth.size(); ++j) {
    const TruthRecord& r = truth[j];
    for (int k = 0; k < kNumImuSlots; ++k) {
      if (rc.imu_at[k]) imus[k].step(r.imu[k]);
    }
    // A stroke reading at each of the stroke sensors' own ticks; held between them.
    if (j % stroke_stride == 0) {
      for (int i = 0; i < 3; ++i) {
        const double len = LengthAt(truth, truth_rate, i, r.t - rc.stroke_latency) +
                           stroke_bias[i] + rc.stroke_noise * stroke_noise[i].standardNormal();
        held_length[i] = Quantise(len, rc.stroke_resolution);
      }
    }
    if (j % stride != 0) continue;
    SensorSample s;
    s.time = r.t;
    s.length = held_length;
    s.has_swing_rates = false;
    s.swing.angle = Quantise(r.joints.swing + rc.swing_noise * swing_noise.standardNormal(),
                             rc.swing_resolution);
    for (int k = 0; k < kNumImuSlots; ++k) {
      if (rc.imu_at[k]) s.imus[k] = imus[k].read();
    }
    if (rc.pressures) {
      s.has_pressures = true;
      for (int i = 0; i < 3; ++i) {
        double cap = r.cylinders[i].p1, rod = r.cylinders[i].p2;
        if (!c.areas.hydraulic) {
          // No hydraulics in the truth: the force F = p_cap A_cap - p_rod A_rod carried by one
          // chamber, the other at 0 (gauge).
          const double f = r.cylinders[i].force;
          cap = f > 0 ? f / c.areas.cap[i] : 0.0;
          rod = f < 0 ? -f / c.areas.rod[i] : 0.0;
        }
        cap += rc.pressure_noise * pressure_noise[i].standardNormal();
        rod += rc.pressure_noise * pressure_noise[3 + i].standardNormal();
        s.pressure_cap[i] = std::clamp(cap, 0.0, rc.pressure_range);  // transducer saturation
        s.pressure_rod[i] = std::clamp(rod, 0.0, rc.pressure_range);
      }
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace tiplab
