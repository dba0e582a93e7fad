// One case of a `tiplab run` results folder made again, for programs outside tiplab
// (`tiplab sensors`, `tiplab score`): the run's experiment file loaded (it must be unchanged:
// same hash as experiment.json), the case's inputs resolved, its ground truth simulated and its
// sensors sampled with the case's seed, exactly as the run did.
#pragma once

#include <string>

#include "experiments/case_data.h"
#include "experiments/experiment.h"

namespace tiplab {

struct ReplayedCase {
  ExperimentSpec spec;
  PreparedCase prepared;
};

// Throws InputError (exit 2) when `dir` is not a run's folder, its experiment file cannot be
// found or has changed, or `index` is not a case of it; std::runtime_error when the simulation
// fails.
ReplayedCase ReplayCase(const std::string& dir, long index);

}  // namespace tiplab
