// claims.md of the paper reproduction: each claim of the SCZMP paper with a verdict and the
// numbers behind it, judged in every condition of the condition matrix and aggregated as
// "supported in k of n conditions", and the paper's stable / unstable outcome per condition.
// Expects scenario 0 = Table 3 (stable inputs), scenario 1 = Table 4, and estimators labelled
// cog, zmp, sczmp and kalman_zmp; a claim whose inputs are absent is marked "not testable here".
#pragma once

#include <string>
#include <vector>

#include "experiments/summary_table.h"

namespace tiplab {

std::string PaperClaims(const SummaryTable& table, const std::vector<CaseResult>& cases);

}  // namespace tiplab
