#include "experiments/case_file.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "common/files.h"
#include "common/input_error.h"

namespace tiplab {
namespace {

using Json = nlohmann::ordered_json;

enum class Kind { kString, kBool, kCount, kNumber, kObject, kArray };

const char* KindName(Kind k) {
  switch (k) {
    case Kind::kString: return "a string";
    case Kind::kBool: return "true or false";
    case Kind::kCount: return "a non-negative integer";
    case Kind::kNumber: return "a number (or null)";
    case Kind::kObject: return "an object";
    case Kind::kArray: return "an array";
  }
  return "?";
}

// Checks `j[key]` (j an object) and turns a null number into NaN.
void Expect(Json& j, const std::string& key, Kind kind, const std::string& file,
            const std::string& where) {
  const std::string name = where.empty() ? key : where + "." + key;
  const auto it = j.find(key);
  if (it == j.end()) throw InputError(SourceLocation{file, 0, 0}, name, "missing");
  Json& v = *it;
  bool ok = false;
  switch (kind) {
    case Kind::kString: ok = v.is_string(); break;
    case Kind::kBool: ok = v.is_boolean(); break;
    case Kind::kCount: ok = v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0); break;
    case Kind::kNumber:
      if (v.is_null()) v = std::numeric_limits<double>::quiet_NaN();
      ok = v.is_number();
      break;
    case Kind::kObject: ok = v.is_object(); break;
    case Kind::kArray: ok = v.is_array(); break;
  }
  if (!ok) {
    throw InputError(SourceLocation{file, 0, 0}, name,
                     std::string("expected ") + KindName(kind) + ", got " + v.dump());
  }
  if (kind == Kind::kCount && v.get<unsigned long long>() > (1ULL << 53)) {
    throw InputError(SourceLocation{file, 0, 0}, name, "out of range: " + v.dump());
  }
}

void ExpectObject(const Json& j, const std::string& file, const std::string& where) {
  if (!j.is_object()) {
    throw InputError(SourceLocation{file, 0, 0}, where,
                     "expected a JSON object, got " + std::string(j.type_name()));
  }
}

}  // namespace

Json ReadJsonFile(const std::string& path) {
  std::string text;
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError(SourceLocation{path, 0, 0}, "",
                     "missing (is this a results folder of tiplab run or merge?)");
  }
  try {
    text = ReadWholeFile(path);
  } catch (const std::exception& e) {
    throw InputError(SourceLocation{path, 0, 0}, "", e.what());
  }
  try {
    return Json::parse(text);
  } catch (const std::exception& e) {
    throw InputError(SourceLocation{path, 0, 0}, "", std::string("not valid JSON: ") + e.what());
  }
}

Json ReadExperimentJson(const std::string& path) {
  Json j = ReadJsonFile(path);
  ExpectObject(j, path, "");
  Expect(j, "name", Kind::kString, path, "");
  Expect(j, "hash", Kind::kString, path, "");
  Expect(j, "cases", Kind::kCount, path, "");
  if (j.contains("paper_claims")) Expect(j, "paper_claims", Kind::kBool, path, "");
  if (j.contains("comparison_claims")) Expect(j, "comparison_claims", Kind::kBool, path, "");
  return j;
}

Json ReadCaseFile(const std::string& path, std::size_t expected_cases) {
  Json j = ReadJsonFile(path);
  ExpectObject(j, path, "");
  for (const char* k : {"scenario", "point", "seed", "truth", "simulation_failure"}) {
    Expect(j, k, Kind::kString, path, "");
  }
  for (const char* k : {"index", "scenario_index", "point_index", "seed_index", "truth_records"}) {
    Expect(j, k, Kind::kCount, path, "");
  }
  for (const char* k : {"scenario_index", "point_index", "seed_index"}) {
    if (j[k].get<unsigned long long>() > static_cast<unsigned long long>(
                                              std::numeric_limits<int>::max())) {
      throw InputError(SourceLocation{path, 0, 0}, k, "out of range: " + j[k].dump());
    }
  }
  for (const char* k : {"condition_index", "sweep_index"}) Expect(j, k, Kind::kCount, path, "");
  Expect(j, "condition", Kind::kString, path, "");
  Expect(j, "condition_axes", Kind::kObject, path, "");
  Expect(j, "simulation_ok", Kind::kBool, path, "");
  Expect(j, "tipover_time", Kind::kNumber, path, "");
  Expect(j, "events", Kind::kObject, path, "");
  for (const char* n : {"front_liftoff", "rear_liftoff", "edge_loading", "no_return",
                        "no_return_dynamic", "tipover"}) {
    Expect(j["events"], n, Kind::kNumber, path, "events");
  }
  Expect(j, "estimators", Kind::kArray, path, "");
  const std::size_t index = j["index"].get<std::size_t>();
  if (index >= expected_cases) {
    throw InputError(SourceLocation{path, 0, 0}, "index",
                     fmt::format("case {} outside this experiment's cases 0..{} (a file of "
                                 "another run?)",
                                 index, expected_cases == 0 ? 0 : expected_cases - 1));
  }
  const std::string name = fmt::format("case_{:06d}.json", index);
  const auto slash = path.rfind('/');
  if (path.substr(slash == std::string::npos ? 0 : slash + 1) != name) {
    throw InputError(SourceLocation{path, 0, 0}, "index",
                     fmt::format("{} holds case {}, whose file is {}", path, index, name));
  }
  std::size_t k = 0;
  for (Json& e : j["estimators"]) {
    const std::string where = fmt::format("estimators[{}]", k++);
    ExpectObject(e, path, where);
    Expect(e, "label", Kind::kString, path, where);
    for (const char* c : {"samples", "invalid", "false_alarms", "edge_samples", "edge_beyond",
                          "episodes", "startup_warnings"}) {
      Expect(e, c, Kind::kCount, path, where);
    }
    for (const char* b : {"event", "missed"}) Expect(e, b, Kind::kBool, path, where);
    for (const char* n : {"margin_rmse", "event_time", "first_warning", "warning_onset",
                          "lead_time"}) {
      Expect(e, n, Kind::kNumber, path, where);
    }
    for (const char* axis : {"x", "y"}) {
      Expect(e, axis, Kind::kObject, path, where);
      for (const char* n : {"rmse", "max_abs", "p95", "bias", "lag", "jitter"}) {
        Expect(e[axis], n, Kind::kNumber, path, where + "." + axis);
      }
    }
  }
  return j;
}

}  // namespace tiplab
