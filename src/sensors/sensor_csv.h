// The sensor streams of a case as CSV (`tiplab sensors`, docs/sensor-csv.md): one row per sample,
// what SensorSample holds, SI units, every value with 17 significant digits so that reading the
// file back gives the same doubles. Each optional channel has a has_<channel> column (0/1): its
// values are meaningful only when it is 1 (they are written either way, so the file reads back
// to the very samples).
#pragma once

#include <string>
#include <vector>

#include "estimation/sensor_sample.h"

namespace tiplab {

// The header line (no newline) and the column names in order.
std::string SensorCsvHeader();
const std::vector<std::string>& SensorCsvColumns();
// One row (no newline).
std::string SensorCsvRow(const SensorSample& s);
// The whole file.
std::string SensorCsv(const std::vector<SensorSample>& samples);

// Reads a file written by SensorCsv back. Throws InputError naming the file, line and column.
std::vector<SensorSample> ParseSensorCsv(const std::string& text, const std::string& file_name);

}  // namespace tiplab
