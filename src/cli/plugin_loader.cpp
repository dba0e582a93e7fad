#include "cli/plugin_loader.h"

#include <dlfcn.h>
#include <fmt/format.h>

#include <stdexcept>

#include "common/input_error.h"
#include "estimation/estimator_factory.h"
#include "estimation/plugin.h"

namespace tiplab::cli {

std::string LoadPlugin(const std::string& path) {
  // A path without a slash would be searched on the library path: name the file itself.
  const std::string file = path.find('/') == std::string::npos ? "./" + path : path;
  // RTLD_NOW: an unresolved symbol is an error here, not a crash in the middle of a run.
  // The handle is never closed: the estimators' code must outlive every run.
  void* handle = dlopen(file.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (!handle) {
    const char* why = dlerror();
    throw InputError(fmt::format("--plugin {}: cannot load: {}", path, why ? why : "unknown"));
  }
  using VersionFn = int (*)();
  using RegisterFn = void (*)();
  auto version = reinterpret_cast<VersionFn>(dlsym(handle, "tiplab_plugin_api_version"));
  auto reg = reinterpret_cast<RegisterFn>(dlsym(handle, "tiplab_plugin_register"));
  if (!version || !reg) {
    throw InputError(fmt::format(
        "--plugin {}: not a tiplab plug-in (it defines no tiplab_plugin_api_version and "
        "tiplab_plugin_register; see estimation/plugin.h)",
        path));
  }
  const int v = version();
  if (v != TIPLAB_PLUGIN_API_VERSION) {
    throw InputError(fmt::format(
        "--plugin {}: built for plug-in API version {}, this tiplab has version {}: rebuild it "
        "against this tiplab's headers",
        path, v, TIPLAB_PLUGIN_API_VERSION));
  }
  const std::size_t before = EstimatorNames().size();
  try {
    reg();
  } catch (const std::invalid_argument& e) {
    throw InputError(fmt::format("--plugin {}: {}", path, e.what()));
  }
  std::string added;
  for (std::size_t i = before; i < EstimatorNames().size(); ++i) {
    added += (added.empty() ? "" : ", ") + EstimatorNames()[i];
  }
  if (added.empty()) {
    throw InputError(fmt::format("--plugin {}: registered no estimator", path));
  }
  return added;
}

}  // namespace tiplab::cli
