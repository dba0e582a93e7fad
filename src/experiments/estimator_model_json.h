// The estimator's model as JSON, for estimators outside tiplab (`tiplab sensors --model-json`,
// docs/sensor-csv.md): what an on-board estimator may know of its machine - pins, mass
// properties, swing axis, cylinders, support rectangle - as plain numbers, so that a program in
// any language reads it with a JSON parser instead of re-implementing the YAML loader.
// Frames and units as in the model file (docs/notation.md): SI; side-plane points (x, z) of S at
// the reference pose; undercarriage mass centre in U; upper structure and links in S.
#pragma once

#include <nlohmann/json.hpp>

#include "model/excavator_model.h"

namespace tiplab {

// Schema version of the file; bumped when a key changes meaning or is removed.
constexpr int kEstimatorModelJsonVersion = 1;

nlohmann::ordered_json EstimatorModelJson(const ExcavatorModel& model);

}  // namespace tiplab
