// Accuracy of one estimator against the ground truth over one case, in U's ground plane:
// errors e(t) = estimate(t) - true CoP(t) at the sensor samples where the machine stands
// (contact force > 0), the estimate is valid, and the tip-over onset (the true CoP's normalised
// margin below event_margin) has not yet come. Warnings are scored over the whole run.
#pragma once

#include <string>
#include <vector>

#include "dynamics/truth_record.h"
#include "estimation/sensor_sample.h"
#include "experiments/case_inputs.h"

namespace tiplab {

struct AxisMetrics {
  double rmse = 0, max_abs = 0, p95 = 0, bias = 0;
  double lag = 0;  // shift of the truth (s, >= 0: the estimate trails) minimising the RMSE
  double jitter = 0;  // RMS of the error's sample-to-sample change: noise, not tracking [m]
};

struct EstimatorMetrics {
  std::string label;
  int samples = 0;         // samples compared
  int invalid = 0;         // samples whose estimate was invalid
  AxisMetrics x, y;
  double margin_rmse = 0;  // normalised-margin error [-]
  bool event = false;      // the truth reached the event margin
  double event_time = -1;  // [s]
  double first_warning = -1;  // first warning of the estimator [s]; -1 none
  double lead_time = 0;    // event_time - first warning at or before it [s] (0 if none)
  bool missed = false;     // an event with no warning at or before it
  int false_alarms = 0;    // warning onsets with no event within the horizon
};

// `truth` at the recording rate, `estimates` at the sensor rate (stride records apart).
EstimatorMetrics EvaluateEstimator(const std::string& label, const std::vector<TruthRecord>& truth,
                                   std::size_t stride, const std::vector<Estimate>& estimates,
                                   const ExcavatorModel& truth_model, const MetricsConfig& config);

}  // namespace tiplab
