// What the machine measures, made from a recorded ground truth: cylinder length sensors with
// Gaussian noise, quantisation and bias; the paper's disturbance (Gaussian noise on each joint
// acceleration, its Figs. 11-12); the swing angle; an optional undercarriage IMU (pitch, roll and
// their rates, with noise). Sampled at `sample_rate`, which must divide the truth's output rate.
// Noise is portable and seeded: each channel draws from its own stream DeriveSeed(seed, channel),
// so enabling one channel never changes another's numbers.
#pragma once

#include <cstdint>
#include <vector>

#include "common/yaml_reader.h"
#include "dynamics/truth_record.h"
#include "estimation/sensor_sample.h"

namespace tiplab {

struct SensorConfig {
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
};

// Keys: sample_rate, stroke_noise, stroke_resolution, stroke_bias [3], joint_accel (bool),
// joint_accel_noise, imu {enabled, angle_noise, rate_noise}: all required (strict); optional
// encoders {enabled, noise, resolution}, upper_imu {enabled, angle_noise, rate_noise}.
SensorConfig ReadSensorConfig(const YamlMap& map);

// Samples the truth records (t = 0 onwards) at the sensor rate. Throws std::invalid_argument
// when the sample rate does not divide the truth's output rate. With encoders, the measured
// boom, arm and bucket angles are turned into the cylinder lengths they imply through `kin`
// (the machine's own model; required then), which is what the estimators read.
std::vector<SensorSample> SampleSensors(const std::vector<TruthRecord>& truth, double truth_rate,
                                        const SensorConfig& config, std::uint64_t seed,
                                        const ExcavatorKinematics* kin = nullptr);

// The record index of each sample (for comparing estimates with the truth).
std::size_t TruthStride(double truth_rate, const SensorConfig& config);

}  // namespace tiplab
