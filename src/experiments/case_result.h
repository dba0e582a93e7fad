// One case of an experiment as stored in cases/case_NNNNNN.json: which inputs it ran (scenario,
// sweep point, condition, seed), what its ground truth did (simulation outcome, tip-over
// events) and each estimator's scores. The one type and the one JSON (de)serialiser shared by
// the runner (writes), the report, the summary and the claims (read), and `tiplab score`.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "truth/tip_events.h"
#include "experiments/metrics.h"

namespace tiplab {

struct CaseResult {
  std::size_t index = 0;  // in the experiment's case order; the file is case_{index:06}.json
  std::string scenario;
  int scenario_index = 0;
  std::string point;  // the sweep point's label
  int point_index = 0;
  int condition_index = 0;
  std::string condition;                                         // its label
  std::vector<std::pair<std::string, std::string>> condition_axes;  // (axis, value label)
  int sweep_index = 0;
  int seed_index = 0;
  std::string seed;   // the case's 64-bit seed in decimal (JSON numbers hold 53 bits)
  std::string truth;  // hash of the ground truth's physical inputs
  bool simulation_ok = false;
  std::string simulation_failure;
  double tipover_time = -1;  // [s]; -1 none
  TipEvents events;
  std::string metrics_event;  // the event warnings are scored against (TipEventNames)
  std::size_t truth_records = 0;
  std::vector<EstimatorMetrics> estimators;  // empty when the simulation failed
};

nlohmann::ordered_json EstimatorMetricsJson(const EstimatorMetrics& m);
nlohmann::ordered_json CaseResultJson(const CaseResult& c);

// The inverse of CaseResultJson, checking every key for presence and type: a truncated,
// hand-edited or stray file is an InputError naming `file` and the key (null numbers, NaN in
// the writer, come back as NaN). Index and file name are checked by ReadCaseFile (case_file.h).
EstimatorMetrics EstimatorMetricsFromJson(const nlohmann::ordered_json& j, const std::string& file,
                                          const std::string& where);
CaseResult CaseResultFromJson(const nlohmann::ordered_json& j, const std::string& file);

}  // namespace tiplab
