// Export macro of the tiplab_sundials shared library. The library is built with
// -fvisibility=hidden; only declarations marked TIPLAB_SUNDIALS_API are visible to callers.
#pragma once

#define TIPLAB_SUNDIALS_API __attribute__((visibility("default")))
