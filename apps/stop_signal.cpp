#include "apps/stop_signal.hpp"

#include <unistd.h>

#include <csignal>

namespace mpcb::apps {

namespace {

std::atomic<bool> g_stop{false};
std::atomic<int> g_signal{0};
static_assert(std::atomic<bool>::is_always_lock_free && std::atomic<int>::is_always_lock_free,
              "set from a signal handler");

extern "C" void on_stop_signal(int sig) {
  g_signal = sig;
  g_stop = true;
  std::signal(sig, SIG_DFL);  // the second one ends the process
  constexpr char message[] =
      "\nmpcb: stopping; drives in progress have 10 s to end, or are driven again next time; finished drives "
      "are kept (again to quit now)\n";
  const ssize_t unused = ::write(STDERR_FILENO, message, sizeof message - 1);
  (void)unused;
}

}  // namespace

const std::atomic<bool>& stop_on_signals() {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  return g_stop;
}

int stop_signal() { return g_signal; }

}  // namespace mpcb::apps
