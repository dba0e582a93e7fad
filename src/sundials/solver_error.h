// Error thrown by the tiplab_sundials solvers: a failed SUNDIALS call (with its flag name and the
// solver's own message) or an exception rethrown from a user callback.
#pragma once

#include <stdexcept>
#include <string>

#include "sundials/export.h"

namespace tiplab::sundials {

class TIPLAB_SUNDIALS_API SolverError : public std::runtime_error {
 public:
  SolverError(const std::string& what, int flag) : std::runtime_error(what), flag_(flag) {}
  // The SUNDIALS return flag (negative), or 0 when a callback threw.
  int flag() const { return flag_; }

 private:
  int flag_;
};

}  // namespace tiplab::sundials
