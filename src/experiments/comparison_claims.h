// claims.md of a train/test experiment (docs/experiments.md, "Fair protocol"): the comparison of
// its estimators on its cases, which `tiplab run` draws from the test set only. Per test cell
// (scenario x condition) the truth's outcome, every estimator's accuracy and warnings (mean ±
// 95 % CI over the seeds), and each estimator against the paper's SCZMP: more accurate, and warns
// earlier at no more false alarms; then pooled over all test cases. With load-sensing
// estimators (those that read the cylinder pressures), where load sensing wins and loses: each
// against the best estimator without it, and a corrected estimator against its uncorrected
// host, per cell, "holds in k of n conditions".
#pragma once

#include <string>
#include <vector>

#include "experiments/summary_table.h"

namespace tiplab {

// An estimator that reads the cylinder pressures (load_sensing, or a `load_correction`), and the
// label of its uncorrected host ("" when it has none in the experiment).
struct LoadSensingLabel {
  std::string label, host;
};

std::string ComparisonClaims(const SummaryTable& table,
                             const std::vector<CaseResult>& cases,
                             const std::string& title,
                             const std::vector<LoadSensingLabel>& load_sensing = {});

}  // namespace tiplab
