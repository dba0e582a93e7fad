// Loading estimator plug-ins (estimation/plugin.h) into the running program.
#pragma once

#include <string>

namespace tiplab::cli {

// dlopen()s `path`, checks its API version and calls its registration. Throws InputError (exit
// 2) when the file cannot be loaded, is not a plug-in (no entry points), was built for another
// API version, or registers an estimator name that exists; the message names the file.
// Returns the estimator names it added.
std::string LoadPlugin(const std::string& path);

}  // namespace tiplab::cli
