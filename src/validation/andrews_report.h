// Files of the Andrews validation study in an output directory:
//   andrews_<method>_<accuracy>.csv  time series t, 7 angles (rad), 7 rates (rad/s)
//   andrews_summary.json             values at t = 0.03, agreement, cost, initial accelerations
//   andrews_summary.md               the same as tables
#pragma once

#include <filesystem>
#include <string>

#include "validation/andrews_validation.h"

namespace tiplab::validation {

// Writes the files; returns the Markdown summary.
std::string WriteAndrewsReport(const AndrewsValidationResult& result,
                               const std::filesystem::path& dir);

}  // namespace tiplab::validation
