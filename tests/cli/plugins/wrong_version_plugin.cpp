// A plug-in built for another API version: the host must refuse it before registering.
#include "estimation/plugin.h"

extern "C" int tiplab_plugin_api_version(void) { return TIPLAB_PLUGIN_API_VERSION + 1; }
extern "C" void tiplab_plugin_register(void) {}
