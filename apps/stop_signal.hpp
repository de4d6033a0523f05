#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a run: the first asks the run to stop after the drives in
// progress (every finished drive is on disk already); a second one ends the process at once.
#include <atomic>

namespace mpcb::apps {

/// Installs the handlers and returns the flag they set.
const std::atomic<bool>& stop_on_signals();
/// The signal that set the flag (0: none).
int stop_signal();

}  // namespace mpcb::apps
