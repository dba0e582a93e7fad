// The one include of Simbody for the project. Debian's Simbody is built with assertions on and
// its State layout changes under NDEBUG: code compiled with NDEBUG segfaults (docs/building.md).
#pragma once

#ifdef NDEBUG
#error "Simbody-using code must not be compiled with NDEBUG (see docs/building.md)"
#endif

#include <Simbody.h>
