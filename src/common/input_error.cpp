#include "common/input_error.h"

namespace tiplab {

std::string FormatLocation(const SourceLocation& where) {
  std::string out = where.file.empty() ? "<input>" : where.file;
  if (where.line > 0) {
    out += ":" + std::to_string(where.line);
    if (where.column > 0) out += ":" + std::to_string(where.column);
  }
  return out;
}

InputError::InputError(const SourceLocation& where, const std::string& key,
                       const std::string& message)
    : std::runtime_error(FormatLocation(where) + ": " + (key.empty() ? "" : key + ": ") + message),
      where_(where),
      key_(key),
      message_(message) {}

}  // namespace tiplab
