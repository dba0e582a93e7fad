// Reading back the JSON files of a results folder (experiment.json, cases/case_NNNNNN.json):
// every key is checked for presence and type, so that a truncated, hand-edited or stray file is
// an InputError naming the file and the key, never a crash or a wrong count. The case schema
// itself is case_result.h.
#pragma once

#include <nlohmann/json.hpp>

#include <string>

#include "experiments/case_result.h"

namespace tiplab {

// experiment.json: name, hash, cases (and optionally paper_claims, comparison_claims).
nlohmann::ordered_json ReadExperimentJson(const std::string& path);

// The stem of case `index`'s files in a results folder: case_000042 (cases/*.json, series/*.csv).
std::string CaseName(std::size_t index);

// One case file. `expected_cases` bounds its index; the file name must be the index's
// (case_000042.json holds index 42).
CaseResult ReadCaseFile(const std::string& path, std::size_t expected_cases);

// Parses a JSON file; InputError naming it if it cannot be read or parsed.
nlohmann::ordered_json ReadJsonFile(const std::string& path);

}  // namespace tiplab
