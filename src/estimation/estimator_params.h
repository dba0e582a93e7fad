// Parameters of every estimator, one struct, read from a YAML map (docs/estimators.md lists
// every key with its default). Each estimator reads the fields that concern it.
#pragma once

#include <string>

#include "common/yaml_reader.h"
#include "estimation/differentiator.h"

namespace tiplab {

// Where ZMP-type estimators take the cylinder accelerations from.
enum class AccelSource {
  kDifferentiate,  // second derivative of the sampled lengths (`differentiation`)
  kMeasured,       // the sample's stroke accelerations, else its joint accelerations
};
// How SCZMP bounds F_diff = ZMP - CoG (docs/estimators.md, "maximum error scope").
enum class ScopeMode {
  kNone,       // no clamp
  kFixed,      // |F_diff,x|, |F_diff,y| <= scope_fixed
  kKinematic,  // the range of F_diff over all stroke accelerations within the cylinders'
               // max_acceleration, at the current posture and rates
};
enum class FilterType { kFirstOrder, kButterworth2 };

struct KalmanParams {
  double jerk_psd = 1.0;            // white stroke-jerk spectral density [m^2/s^5]
  double length_sigma = 1e-4;       // length measurement noise [m]
  double stroke_accel_sigma = 0.5;  // stroke-acceleration measurement noise [m/s^2]
  double joint_accel_sigma = 2.0;   // joint-acceleration measurement noise [rad/s^2]
  bool use_accel = true;            // fuse measured accelerations when the sample has them
  bool use_imu = false;             // tilt gravity by the IMU's pitch and roll
  bool base_rocking = false;        // with use_imu: add the base's rotation about the last
                                    // estimate, from the IMU rates and their derivative
  bool rotational_inertia = true;   // add the links' planar I alpha term
};

struct EstimatorParams {
  double sample_period = 0.01;     // nominal sample period T [s] (filters, differentiators)
  double warning_threshold = 0.1;  // warn when the normalised margin falls below [-]
  // ZMP, SCZMP
  AccelSource accel_source = AccelSource::kDifferentiate;
  DifferentiatorConfig differentiation;  // rates always, accelerations with kDifferentiate
  bool rotational_inertia = false;       // add the links' planar I alpha term (paper: no)
  // SCZMP
  ScopeMode scope_mode = ScopeMode::kKinematic;
  double scope_fixed = 0.05;  // [m], kFixed only
  FilterType filter = FilterType::kButterworth2;
  double cutoff_hz = 5.0;     // low-pass cut-off for F_diff [Hz]
  // kalman_zmp
  KalmanParams kalman;
};

// Reads the keys of `map` (all optional; unknown keys are errors) over the defaults, and calls
// map.finish(). Nested maps: differentiation {method, window, order}, scope {mode, fixed},
// filter {type, cutoff_hz}, kalman {...}. Throws InputError with file:line:col.
EstimatorParams ReadEstimatorParams(const YamlMap& map);

const char* AccelSourceName(AccelSource s);
const char* ScopeModeName(ScopeMode m);
const char* FilterTypeName(FilterType f);

}  // namespace tiplab
