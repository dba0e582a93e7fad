// The fully resolved inputs of one case: the sweep point's settings applied to the experiment's
// model, scenario, sensors, estimators and metrics, then loaded strictly.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "dynamics/scenario.h"
#include "estimation/estimator_params.h"
#include "sensors/sensor_model.h"
#include "experiments/experiment.h"
#include "model/excavator_model.h"

namespace tiplab {

struct MetricsConfig {
  double event_margin = 0.05;    // true tip-over onset: the true CoP's normalised margin below
  double warning_horizon = 1.0;  // a warning with no event within this is a false alarm [s]
};

struct ResolvedEstimator {
  std::string label, name;
  EstimatorParams params;
};

struct CaseInputs {
  CaseId id;
  std::string point_label;
  ExcavatorModel model, estimator_model;
  Scenario scenario;
  SensorConfig sensors;
  std::vector<ResolvedEstimator> estimators;
  MetricsConfig metrics;
  std::uint64_t seed = 0;      // noise seed of this case
  std::string physical_key;    // equal keys: the same ground truth (model + scenario texts +
                               // the content of the files they read)
};

CaseInputs ResolveCase(const ExperimentSpec& e, const CaseId& id);
// The noise seed of a case: DeriveSeed(seed_base, seed index); the same for every sweep point
// (common random numbers: sweep points differ by their settings, not by their noise draws).
std::uint64_t CaseSeed(const ExperimentSpec& e, const CaseId& id);

}  // namespace tiplab
