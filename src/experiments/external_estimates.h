// Estimates computed outside tiplab (Python, MATLAB, ...), read from CSV for `tiplab score`
// (docs/sensor-csv.md): columns t, x, y and optionally warning and valid, one row per sensor
// sample of the case (the rows of `tiplab sensors`), in U's ground plane [s, m, m, 0/1, 0/1].
#pragma once

#include <string>
#include <vector>

#include "estimation/sensor_sample.h"
#include "model/support.h"

namespace tiplab {

// A row's t may differ from its sample's time by at most this [s]: 1 us, far below any sample
// period (>= 1 ms) and above the rounding of a time printed with 7 significant digits up to 10 s.
constexpr double kEstimateTimeTolerance = 1e-6;

// Reads the estimates of the case whose sensor samples are at `sample_times`. The normalised
// margin is the point's in the estimator model's support rectangle `support`, as for a built-in
// estimator; warning defaults to 0 and valid to 1. Throws InputError naming the file and line
// for a missing column t/x/y, a row count other than the samples', times that are not
// increasing or not the samples', a non-finite value, a flag other than 0/1.
std::vector<Estimate> ParseEstimateCsv(const std::string& text, const std::string& file_name,
                                       const std::vector<double>& sample_times,
                                       const SupportRectangle& support);

}  // namespace tiplab
