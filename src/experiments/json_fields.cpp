#include "experiments/json_fields.h"

#include <limits>

#include "common/input_error.h"

namespace tiplab {

JsonFields::JsonFields(const nlohmann::ordered_json& j, std::string file, std::string where)
    : j_(j), file_(std::move(file)), where_(std::move(where)) {
  if (!j_.is_object()) {
    throw InputError(SourceLocation{file_, 0, 0}, where_,
                     "expected a JSON object, got " + std::string(j_.type_name()));
  }
}

const nlohmann::ordered_json& JsonFields::at(const std::string& key) const {
  const auto it = j_.find(key);
  if (it == j_.end()) throw InputError(SourceLocation{file_, 0, 0}, path(key), "missing");
  return *it;
}

void JsonFields::fail(const std::string& key, const std::string& expected) const {
  throw InputError(SourceLocation{file_, 0, 0}, path(key),
                   "expected " + expected + ", got " + at(key).dump());
}

std::string JsonFields::string(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_string()) fail(key, "a string");
  return v.get<std::string>();
}

bool JsonFields::boolean(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_boolean()) fail(key, "true or false");
  return v.get<bool>();
}

std::size_t JsonFields::count(const std::string& key) const {
  const auto& v = at(key);
  const bool ok = v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
  if (!ok) fail(key, "a non-negative integer");
  if (v.get<unsigned long long>() > (1ULL << 53)) {
    throw InputError(SourceLocation{file_, 0, 0}, path(key), "out of range: " + v.dump());
  }
  return static_cast<std::size_t>(v.get<unsigned long long>());
}

int JsonFields::index(const std::string& key) const {
  const std::size_t n = count(key);
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max())) {
    throw InputError(SourceLocation{file_, 0, 0}, path(key), "out of range: " + at(key).dump());
  }
  return static_cast<int>(n);
}

double JsonFields::number(const std::string& key) const {
  const auto& v = at(key);
  if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
  if (!v.is_number()) fail(key, "a number (or null)");
  return v.get<double>();
}

JsonFields JsonFields::object(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_object()) fail(key, "an object");
  return JsonFields(v, file_, path(key));
}

const nlohmann::ordered_json& JsonFields::array(const std::string& key) const {
  const auto& v = at(key);
  if (!v.is_array()) fail(key, "an array");
  return v;
}

}  // namespace tiplab
