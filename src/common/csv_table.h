// A strictly read numeric CSV table: one header line of column names, then rows of numbers (or
// empty fields, read as NaN, where `allow_empty`). Every row must have as many fields as the
// header; a field must be a whole decimal number (no trailing text). Errors are InputErrors
// naming the file, the line and the column.
#pragma once

#include <string>
#include <vector>

namespace tiplab {

class CsvTable {
 public:
  static CsvTable Read(const std::string& path, bool allow_empty = false);
  static CsvTable Parse(const std::string& text, const std::string& file_name,
                        bool allow_empty = false);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return data_.size(); }
  bool has(const std::string& column) const { return index(column) >= 0; }
  // The column's values; throws InputError naming the file when it is missing.
  std::vector<double> column(const std::string& name) const;
  double at(std::size_t row, const std::string& name) const;

 private:
  int index(const std::string& name) const;
  int require(const std::string& name) const;

  std::string file_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> data_;
};

}  // namespace tiplab
