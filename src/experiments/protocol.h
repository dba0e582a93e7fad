// The train/test protocol of an experiment file (docs/experiments.md, "Fair protocol"):
//   train: {scenarios: [...], seeds: {base, count}, conditions: {...}, sweep: {...}}   the
//          tuning set of `tiplab tune` (its optional condition matrix and sweep replace the
//          experiment's: other grounds, other payloads)
//   tuning: {false_alarm_penalty, missed_penalty, lead_reward, passes}   its objective
//   tuned_parameters: FILE   parameters written by `tiplab tune`, replacing the estimators'
// all optional. `scenarios` and `seeds` stay the test set, the only cases `tiplab run` scores.
// A test scenario that also appears in train, or a shared seed base, is an error; so is a tuned
// file made for another estimator model or another set of estimators.
#pragma once

#include <string>
#include <vector>

#include "common/yaml_reader.h"
#include "experiments/experiment.h"

namespace tiplab {

// Reads the keys above from the experiment's top map into `e` (after its scenarios, seeds and
// estimators). With apply_tuned, replaces each estimator's params by the tuned file's.
void ReadProtocol(const YamlMap& top, const std::string& dir, bool apply_tuned, ExperimentSpec* e);

// Identity of the estimators' model in a tuned file: the hash of its canonical text.
std::string EstimatorModelHash(const ExperimentSpec& e);

// The tuned-parameter file for `e` with `tuned` in place of its estimators (same labels and
// names, in order), and a comment line per estimator (its objective on train).
std::string TunedParametersYaml(const ExperimentSpec& e, const std::vector<EstimatorSpec>& tuned,
                                const std::vector<std::string>& comments);

}  // namespace tiplab
