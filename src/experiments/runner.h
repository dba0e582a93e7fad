// Runs the cases of an experiment (or of one shard of it) on a pool of threads and writes each
// finished case to disk at once (atomically), so that a killed run loses only the cases in
// flight and a rerun resumes. A physical case's ground truth is simulated once per process and
// shared by every seed, sensor, estimator and metrics variation on it.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "experiments/experiment.h"
#include "experiments/metrics.h"

namespace tiplab {

struct RunOptions {
  std::string out_dir;
  int threads = 1;
  int shard_index = 0, shard_count = 1;
  bool progress = true;  // progress bar on a terminal, log lines otherwise
};

struct RunSummary {
  std::size_t cases_total = 0;    // in this shard
  std::size_t cases_skipped = 0;  // already on disk (resumed)
  std::size_t cases_run = 0;
  std::size_t cases_failed = 0;   // simulation failed (reported, not fatal)
  std::size_t simulations = 0;    // ground truths simulated
  double wall_seconds = 0;
};

// Throws InputError when out_dir holds another experiment's results or the shard is invalid.
RunSummary RunExperiment(const ExperimentSpec& e, const RunOptions& opts);

// The experiment's identity (FNV-1a of its canonical text), as 16 hex digits.
std::string ExperimentHash(const ExperimentSpec& e);

}  // namespace tiplab
