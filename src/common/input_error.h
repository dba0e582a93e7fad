// Errors in user input (model files, experiment files, command lines).
#pragma once

#include <stdexcept>
#include <string>

namespace tiplab {

// Where in an input file a value came from. line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// An input error whose message has the form "file:line:col: key: message", so that editors and
// humans find the offending line. Thrown by the strict loaders; never caught and ignored.
class InputError : public std::runtime_error {
 public:
  InputError(const SourceLocation& where, const std::string& key, const std::string& message);
  explicit InputError(const std::string& message)
      : std::runtime_error(message), message_(message) {}

  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }  // without place and key

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

std::string FormatLocation(const SourceLocation& where);

}  // namespace tiplab
