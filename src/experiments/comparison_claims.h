// claims.md of a train/test experiment (docs/experiments.md, "Fair protocol"): the comparison of
// its estimators on its cases, which `tiplab run` draws from the test set only. Per test cell
// (scenario x condition) the truth's outcome, every estimator's accuracy and warnings (mean ±
// 95 % CI over the seeds), and each estimator against the paper's SCZMP: more accurate, and warns
// earlier at no more false alarms; then pooled over all test cases.
#pragma once

#include <string>
#include <vector>

#include "experiments/summary_table.h"

namespace tiplab {

std::string ComparisonClaims(const SummaryTable& table,
                             const std::vector<CaseResult>& cases,
                             const std::string& title);

}  // namespace tiplab
