// Internal to tiplab_sundials: carries C++ exceptions and solver messages across the C
// interface of SUNDIALS. A callback must not unwind through C frames, so trampolines catch,
// store, return -1 (unrecoverable), and the calling method rethrows once SUNDIALS returns.
#pragma once

#include <exception>
#include <string>
#include <utility>

#include "sundials/solver_error.h"

namespace tiplab::sundials::detail {

class CallbackGuard {
 public:
  // Runs f; returns 0 on success, -1 (and stores the exception) if it threw.
  template <typename F>
  int Run(F&& f) noexcept {
    try {
      std::forward<F>(f)();
      return 0;
    } catch (...) {
      if (!pending_) pending_ = std::current_exception();
      return -1;
    }
  }
  // SUNDIALS error handler payload: the last message the solver reported.
  void SetMessage(const char* function, const char* msg) {
    message_ = std::string(function ? function : "?") + ": " + (msg ? msg : "");
  }
  // After a SUNDIALS call returned flag: rethrow a stored callback exception, or throw
  // SolverError for a negative flag.
  void Check(int flag, const char* what, const char* flag_name) {
    if (pending_) {
      std::exception_ptr e = pending_;
      pending_ = nullptr;
      std::rethrow_exception(e);
    }
    if (flag < 0) {
      std::string text = std::string(what) + " failed with " + (flag_name ? flag_name : "?");
      if (!message_.empty()) text += " (" + message_ + ")";
      message_.clear();
      throw SolverError(text, flag);
    }
  }

 private:
  std::exception_ptr pending_;
  std::string message_;
};

}  // namespace tiplab::sundials::detail
