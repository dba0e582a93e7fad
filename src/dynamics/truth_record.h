// Measuring the ground truth of a Simbody state into a TruthRecord (the plain record is
// truth/truth_record.h, with its frames), and the record's CSV form (docs/ground-truth.md is the
// data dictionary).
#pragma once

#include <string>

#include "dynamics/excavator_system.h"
#include "truth/tip_events.h"
#include "truth/truth_record.h"

namespace tiplab {

// The body that carries the IMU of a site.
BodyIndex BodyOfImu(ImuSite site);

// Measures a state realized to Stage::Acceleration.
TruthRecord MeasureTruth(const ExcavatorSystem& sys, const SimTK::State& s);

// CSV header and row (fixed column order; see docs/ground-truth.md).
std::string TruthCsvHeader();
std::string TruthCsvRow(const TruthRecord& r);
// The row appended to `out` (no newline): a streaming writer reuses one buffer.
void AppendTruthCsvRow(const TruthRecord& r, std::string* out);

}  // namespace tiplab
