// Provenance of this build, written beside every run's results.
#pragma once

namespace tiplab {

const char* GitRevision();     // `git describe --always --dirty` at configure time, or "unknown"
const char* SimbodyVersion();  // as found by CMake

}  // namespace tiplab
