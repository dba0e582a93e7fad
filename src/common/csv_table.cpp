#include "common/csv_table.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "common/input_error.h"

namespace tiplab {
namespace {

std::vector<std::string> SplitFields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  for (char c : line) {
    if (c == ',') {
      out.push_back(field);
      field.clear();
    } else if (c != '\r') {
      field += c;
    }
  }
  out.push_back(field);
  return out;
}

}  // namespace

CsvTable CsvTable::Read(const std::string& path, bool allow_empty) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("{}: cannot be read", path));
  std::ostringstream s;
  s << in.rdbuf();
  return Parse(s.str(), path, allow_empty);
}

CsvTable CsvTable::Parse(const std::string& text, const std::string& file, bool allow_empty) {
  CsvTable t;
  t.file_ = file;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      t.columns_ = SplitFields(line);
      for (const std::string& c : t.columns_) {
        if (c.empty()) throw InputError(fmt::format("{}:1: an empty column name", file));
      }
      continue;
    }
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> fields = SplitFields(line);
    if (fields.size() != t.columns_.size()) {
      throw InputError(fmt::format("{}:{}: {} fields where the header has {}", file, number,
                                   fields.size(), t.columns_.size()));
    }
    std::vector<double> row(fields.size());
    for (std::size_t i = 0; i < fields.size(); ++i) {
      const std::string& f = fields[i];
      if (f.empty()) {
        if (!allow_empty) {
          throw InputError(fmt::format("{}:{}: {}: empty field", file, number, t.columns_[i]));
        }
        row[i] = NAN;
        continue;
      }
      char* end = nullptr;
      errno = 0;
      const double v = std::strtod(f.c_str(), &end);
      if (end == f.c_str() || *end != '\0' || errno == ERANGE) {
        throw InputError(
            fmt::format("{}:{}: {}: '{}' is not a number", file, number, t.columns_[i], f));
      }
      row[i] = v;
    }
    t.data_.push_back(std::move(row));
  }
  if (t.columns_.empty()) throw InputError(fmt::format("{}: no header line", file));
  return t;
}

int CsvTable::index(const std::string& name) const {
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    if (columns_[i] == name) return static_cast<int>(i);
  }
  return -1;
}

int CsvTable::require(const std::string& name) const {
  const int i = index(name);
  if (i < 0) throw InputError(fmt::format("{}: no column '{}'", file_, name));
  return i;
}

std::vector<double> CsvTable::column(const std::string& name) const {
  const int i = require(name);
  std::vector<double> out;
  out.reserve(data_.size());
  for (const auto& r : data_) out.push_back(r[static_cast<std::size_t>(i)]);
  return out;
}

double CsvTable::at(std::size_t row, const std::string& name) const {
  return data_.at(row)[static_cast<std::size_t>(require(name))];
}

}  // namespace tiplab
