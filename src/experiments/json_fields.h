// Typed, checked reads of the JSON files tiplab writes (results folders): a missing key or a
// value of the wrong type is an InputError naming the file and the key's dotted path.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace tiplab {

class JsonFields {
 public:
  // `j` must be an object; `where` is its dotted path in the file ("" for the top level).
  JsonFields(const nlohmann::ordered_json& j, std::string file, std::string where = "");

  std::string string(const std::string& key) const;
  bool boolean(const std::string& key) const;
  std::size_t count(const std::string& key) const;  // a non-negative integer <= 2^53
  int index(const std::string& key) const;          // a count that fits an int
  double number(const std::string& key) const;      // null reads as NaN
  JsonFields object(const std::string& key) const;
  const nlohmann::ordered_json& array(const std::string& key) const;
  bool has(const std::string& key) const { return j_.contains(key); }
  const nlohmann::ordered_json& json() const { return j_; }
  std::string path(const std::string& key) const { return where_.empty() ? key : where_ + "." + key; }
  const std::string& file() const { return file_; }

 private:
  const nlohmann::ordered_json& at(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const std::string& expected) const;

  const nlohmann::ordered_json& j_;
  std::string file_, where_;
};

}  // namespace tiplab
