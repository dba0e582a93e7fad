// Reading a scenario's optional `loads:` section (docs/loads.md for the keys): point loads,
// the payload schedule, a prescribed tip-force file, the digging law and the bucket-ground
// contact. Strict like every input: unknown or missing keys, NaN, negative parameters, unordered
// times and malformed force files stop with `file:line:col: key: message`.
#pragma once

#include <string>
#include <vector>

#include "common/yaml_reader.h"
#include "dynamics/external_loads.h"
#include "dynamics/stroke_command.h"

namespace tiplab {

// Fills *loads and appends to *point_loads; a file read is appended to *files (identity).
void ReadScenarioLoads(const YamlMap& map, std::vector<PointLoad>* point_loads,
                       ScenarioLoads* loads, std::vector<InputFile>* files);

// Parses a tip-force file: one header line naming the columns t, fx, fz and optionally fy (any
// order, case-insensitive, spaces allowed), `#` comments and empty lines, then rows of finite
// numbers with strictly increasing t. `path` names the file in messages.
TipForceSeries ParseTipForceCsv(const std::string& text, const std::string& path);

}  // namespace tiplab
