// SIGINT and SIGTERM as a flag that long loops poll, so that a run interrupted from the
// keyboard or by a scheduler finishes the record in hand and writes what it has.
#pragma once

#include <atomic>

namespace tiplab {

// Installs the handlers (once per process). The first signal sets the flag; the handler then
// resets itself, so a second one ends the process at once.
void CatchInterrupts();
// 0 until a caught signal; then its number (exit with 128 + it).
const std::atomic<int>& InterruptSignal();

}  // namespace tiplab
