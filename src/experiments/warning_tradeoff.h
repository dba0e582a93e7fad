// Warning trade-off curves (docs/experiments.md, "Warning trade-off"): per estimator, lead time
// against false alarms per minute as the warning threshold varies, everything else of the
// estimator's warning (hysteresis, debounce) as configured. Each estimator runs once per case;
// the warning at another threshold is recomputed from its (normalised margin, valid) series by
// the same WarningLogic the estimator uses (warning_logic.h), so at the estimator's own
// threshold the curve reproduces its warnings exactly. Scored by EvaluateEstimator (metrics.h).
#pragma once

#include <string>
#include <vector>

#include "experiments/case_data.h"

namespace tiplab {

struct TradeoffPoint {
  std::string label;
  double threshold = 0;
  double false_alarms_per_minute = 0;
  double mean_lead_time = 0;  // over the events warned of [s]; 0 when none
  int events = 0, missed = 0;
};

// Estimates with the warning recomputed at `threshold` (the other warning settings of `p`).
std::vector<Estimate> RewarnAt(const std::vector<Estimate>& estimates, const EstimatorParams& p,
                               double threshold);

std::vector<TradeoffPoint> WarningTradeoff(const std::vector<PreparedCase>& cases,
                                           const std::vector<double>& thresholds);

std::string TradeoffCsv(const std::vector<TradeoffPoint>& points);
std::string TradeoffMarkdown(const std::vector<TradeoffPoint>& points);

}  // namespace tiplab
