// What the machine measures, made from a recorded ground truth, in one of two named sets
// (docs/estimators.md, "Sensor sets"):
//  - `paper`: the SCZMP paper's idealisation, kept and labelled as such: cylinder lengths with
//    Gaussian noise, quantisation and bias; Gaussian noise on the *exact* joint accelerations
//    (its Figs. 11-12); exact swing angle, rate and acceleration; optional IMUs that report
//    attitude (relative to gravity) and rates with white noise.
//  - `realistic`: only what a machine carries: stroke sensors (noise, resolution, a per-case
//    bias, latency, own sample rate); MEMS IMUs on U, S, boom and arm giving specific force
//    (a - g, bias, scale error, noise density, bandwidth) and angular rate (bias, noise density)
//    in the sensor frame; a swing encoder (angle only); cap and rod pressure transducers.
//    No joint rate or acceleration is handed to an estimator (realistic_sensors.cpp).
// Sampled at `sample_rate`, which must divide the truth's output rate. Noise is portable and
// seeded: each channel draws from its own stream DeriveSeed(seed, channel), so enabling one
// channel never changes another's numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "common/yaml_reader.h"
#include "truth/truth_record.h"
#include "estimation/sensor_sample.h"

namespace tiplab {

enum class SensorSet { kPaper, kRealistic };
const char* SensorSetName(SensorSet s);

// The realistic set's parameters. Bias and scale errors are drawn once per case (turn-on
// repeatability) from N(0, sigma^2); white noise is given as a density and added at the truth's
// rate, then band-limited by a first-order low-pass at bandwidth_hz.
struct RealisticSensorConfig {
  // Stroke (cylinder length) sensors.
  double stroke_noise = 0;       // 1-sigma white noise per reading [m]
  double stroke_resolution = 0;  // quantisation step [m]; 0: none
  double stroke_bias_sigma = 0;  // per-case offset [m]
  double stroke_latency = 0;     // reading at t is the length at t - latency [s]
  double stroke_rate = 0;        // own sample rate [Hz], held between readings; 0: sample_rate
  // IMUs.
  bool imu_at[4] = {false, false, false, false};  // by ImuSlot: undercarriage, upper, boom, arm
  double accel_bias_sigma = 0;     // [m/s^2]
  double accel_scale_sigma = 0;    // [-]
  double accel_noise_density = 0;  // [m/s^2/sqrt(Hz)]
  double gyro_bias_sigma = 0;      // [rad/s]
  double gyro_noise_density = 0;   // [rad/s/sqrt(Hz)]
  double imu_bandwidth_hz = 0;     // first-order low-pass of both [Hz]
  // Swing encoder.
  double swing_noise = 0, swing_resolution = 0;  // [rad]
  // Pressure transducers (cap and rod side of each cylinder).
  bool pressures = false;
  double pressure_noise = 0;  // 1-sigma [Pa]
  double pressure_range = 0;  // full scale [Pa]: readings saturate at 0 and at the range
};

// The truth's cylinder areas, to turn a non-hydraulic drive's force into chamber pressures.
struct CylinderAreas {
  bool hydraulic = false;  // the truth has chamber pressures (drive: hydraulic)
  double cap[3] = {0, 0, 0}, rod[3] = {0, 0, 0};  // [m^2]
};

struct SensorConfig {
  SensorSet set = SensorSet::kPaper;
  double sample_rate = 100;          // [Hz]
  double stroke_noise = 0;           // 1-sigma length noise [m]
  double stroke_resolution = 0;      // quantisation step of the length sensors [m]; 0: none
  Eigen::Vector3d stroke_bias = Eigen::Vector3d::Zero();  // [m]
  bool joint_accel = true;           // the sample carries joint accelerations (paper's route)
  double joint_accel_noise = 0;      // 1-sigma noise on each joint acceleration [rad/s^2]
  bool encoders = false;             // joint-angle encoders replace the cylinder length sensors
  double encoder_noise = 0;          // 1-sigma encoder angle noise [rad]
  double encoder_resolution = 0;     // encoder quantisation step [rad]; 0: none
  bool imu = false;                  // undercarriage IMU present
  double imu_angle_noise = 0;        // [rad]
  double imu_rate_noise = 0;         // [rad/s]
  bool upper_imu = false;            // IMU on the upper structure present
  double upper_imu_angle_noise = 0;  // [rad]
  double upper_imu_rate_noise = 0;   // [rad/s]
  RealisticSensorConfig realistic;   // set: realistic only
  CylinderAreas areas;               // set by the caller from the truth model (pressures)
};

// Keys: `set` (paper | realistic), sample_rate, then per set (docs/estimators.md):
// paper: stroke_noise, stroke_resolution, stroke_bias [3], joint_accel (bool),
//   joint_accel_noise, imu {enabled, angle_noise, rate_noise}: all required (strict); optional
//   encoders {enabled, noise, resolution}, upper_imu {enabled, angle_noise, rate_noise}.
// realistic: strokes {noise, resolution, bias_sigma, latency, sample_rate},
//   imus {at: [undercarriage, upper, boom, arm], accel_bias_sigma, accel_scale_sigma,
//   accel_noise_density, gyro_bias_sigma, gyro_noise_density, bandwidth_hz},
//   swing_encoder {noise, resolution}, pressures {enabled, noise, range}: all required.
SensorConfig ReadSensorConfig(const YamlMap& map);

// Samples the truth records (t = 0 onwards) at the sensor rate. Throws std::invalid_argument
// when the sample rate does not divide the truth's output rate. With encoders, the measured
// boom, arm and bucket angles are turned into the cylinder lengths they imply through `kin`
// (the machine's own model; required then), which is what the estimators read.
std::vector<SensorSample> SampleSensors(const std::vector<TruthRecord>& truth, double truth_rate,
                                        const SensorConfig& config, std::uint64_t seed,
                                        const ExcavatorKinematics* kin = nullptr);

// The realistic set (realistic_sensors.cpp); SampleSensors calls it for set: realistic.
std::vector<SensorSample> SampleRealisticSensors(const std::vector<TruthRecord>& truth,
                                                 double truth_rate, const SensorConfig& config,
                                                 std::uint64_t seed);

// The record index of each sample (for comparing estimates with the truth).
std::size_t TruthStride(double truth_rate, const SensorConfig& config);

}  // namespace tiplab
