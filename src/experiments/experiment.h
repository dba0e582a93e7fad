// An experiment file (experiments/*.yaml; docs/experiments.md): a model, physical scenarios,
// sensors, estimators, metrics, seeds and sweep axes. Loaded strictly; every case resolved and
// checked on load, so a bad value fails before anything runs.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "common/input_error.h"
#include "common/yaml_reader.h"

namespace tiplab {

struct EstimatorSpec {
  std::string label;  // unique within the experiment; the name by default
  std::string name;   // estimator type (cog, zmp, sczmp, kalman_zmp)
  YAML::Node params;  // its parameter map (may be empty)
};

// One point of the sweep: the values it sets, by dotted path.
struct SweepPoint {
  std::vector<std::pair<std::string, YAML::Node>> settings;
  std::string label;  // "path=value, ..." or "base"
};

// The tuning objective of `tiplab tune` (docs/experiments.md, "Fair protocol"), per estimator
// over the train cases: J = mean margin RMSE + false_alarm_penalty * false alarms per minute
// + missed_penalty * missed events / events - lead_reward * mean lead time [s].
struct TuningConfig {
  double false_alarm_penalty = 0.02;
  double missed_penalty = 1.0;
  double lead_reward = 0.05;
  int passes = 2;  // coordinate-descent passes over the estimator's parameter grid
};

struct ExperimentSpec {
  std::string name, description;
  std::string file;   // the experiment file
  std::string model_file, estimator_model_file;
  YAML::Node model, estimator_model;          // parsed model files
  std::vector<YAML::Node> scenarios;          // scenario maps
  std::vector<std::string> scenario_sources;  // where each came from
  YAML::Node sensors, metrics;
  std::vector<EstimatorSpec> estimators;
  std::uint64_t seed_base = 0;
  int seed_count = 1;
  std::vector<SweepPoint> points;  // at least one ("base")
  bool time_series = true;         // write per-case estimate time series
  bool truth_series = true;        // write each ground truth's CSV
  bool paper_claims = false;       // write claims.md (paper reproduction)
  std::string canonical;           // canonical text of everything above (identity of results)
  // Train/test protocol: `scenarios` x `seeds` are the test set, the only cases `tiplab run`
  // scores; the train set is what `tiplab tune` tunes on (empty: no protocol).
  std::vector<YAML::Node> train_scenarios;
  std::vector<std::string> train_scenario_sources;
  std::uint64_t train_seed_base = 0;
  int train_seed_count = 0;
  TuningConfig tuning;
  std::string tuned_file;  // tuned_parameters: its params replaced the estimators' ("" none)

  std::size_t caseCount() const {
    return scenarios.size() * points.size() * static_cast<std::size_t>(seed_count);
  }
};

// Case index = ((scenario * points) + point) * seeds + seed.
struct CaseId {
  std::size_t index = 0;
  int scenario = 0, point = 0, seed = 0;
};
CaseId CaseOf(const ExperimentSpec& e, std::size_t index);

// Loads and validates (including every case's resolved model, scenario, sensors and estimator
// parameters). With apply_tuned, a `tuned_parameters` file replaces the estimators' params
// (`tiplab tune` loads without). Throws InputError.
ExperimentSpec LoadExperiment(const std::string& path, bool apply_tuned = true);

// A scenario list (`scenarios:`, `train.scenarios:`): inline maps or {file: ...} entries.
void ReadScenarioList(const YamlSeq& seq, const std::string& dir, const std::string& where,
                      std::vector<YAML::Node>* scenarios, std::vector<std::string>* sources);

// The experiment with its train set in place of the test set (scenarios, seeds): what
// `tiplab tune` resolves and simulates. Requires a train set.
ExperimentSpec TrainSpec(const ExperimentSpec& e);

}  // namespace tiplab
