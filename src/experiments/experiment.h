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

namespace tiplab {

struct EstimatorSpec {
  std::string label;  // unique within the experiment; the name by default
  std::string name;   // estimator type (cog, zmp, sczmp, kalman_zmp)
  YAML::Node params;  // its parameter map (may be empty)
};

// One point of the sweep: the values it sets, by dotted path. With a condition matrix
// (`conditions:`), the points are every condition crossed with every sweep point, condition
// major: the condition's overrides first, then the sweep point's.
struct SweepPoint {
  std::vector<std::pair<std::string, YAML::Node>> settings;
  std::string label;  // "path=value, ..." or "base"; with conditions, "<condition> | <point>"
  int condition = 0;    // index into ExperimentSpec::conditions
  int sweep_index = 0;  // index of the sweep point within its condition (0: the sweep's first)
};

// One condition of the condition matrix: a labelled set of overrides, one value per axis.
struct Condition {
  std::string label;  // "axis=value, ..." or "default" without a matrix
  std::vector<std::pair<std::string, std::string>> values;  // (axis name, value label)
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
  std::vector<Condition> conditions;  // at least one ("default")
  std::size_t sweep_points = 1;       // sweep points per condition
  bool time_series = true;         // write per-case estimate time series
  bool truth_series = true;        // write each ground truth's CSV
  bool paper_claims = false;       // write claims.md (paper reproduction)
  std::string canonical;           // canonical text of everything above (identity of results)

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
// parameters). Throws InputError.
ExperimentSpec LoadExperiment(const std::string& path);

}  // namespace tiplab
