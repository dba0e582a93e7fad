// A human-readable summary of a model: what `tiplab check` prints.
#pragma once

#include <string>

#include "model/excavator_model.h"

namespace tiplab {

std::string SummariseModel(const ExcavatorModel& model);

}  // namespace tiplab
