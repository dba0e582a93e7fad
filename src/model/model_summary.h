// A human-readable summary of a model: what `tiplab check` prints.
#pragma once

#include <string>
#include <vector>

#include "model/excavator_model.h"

namespace tiplab {

std::string SummariseModel(const ExcavatorModel& model);
// What a model allows but a user most likely did not mean (a centre of mass outside the
// support polygon at the reference pose), one line each, naming the file.
std::vector<std::string> ModelWarnings(const ExcavatorModel& model);

}  // namespace tiplab
