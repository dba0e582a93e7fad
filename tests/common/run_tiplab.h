// Runs the built tiplab program from a test (TIPLAB_BINARY_DIR names the build folder): its exit
// code (-1 if it did not exit normally) and everything it printed, stdout and stderr, in order.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

namespace tiplab::testing {

struct TiplabResult {
  int exit_code = -1;
  std::string output;
};

// `args` as on a shell command line; the output goes through `log_path` (a file of the test's).
inline TiplabResult RunTiplab(const std::string& args, const std::string& log_path) {
  const std::string cmd =
      std::string(TIPLAB_BINARY_DIR) + "/tiplab " + args + " > " + log_path + " 2>&1";
  const int status = std::system(cmd.c_str());
  std::ifstream in(log_path);
  std::stringstream ss;
  ss << in.rdbuf();
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

}  // namespace tiplab::testing
