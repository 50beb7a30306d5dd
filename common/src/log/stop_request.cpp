#include "kiln/log/stop_request.hpp"

#include <atomic>
#include <csignal>
#include <cstdlib>
#include <unistd.h>

namespace kiln {

namespace {
std::atomic<int> signals_seen{0};

extern "C" void on_stop_signal(int) {
  if (signals_seen.fetch_add(1) >= 1) _exit(stopped_exit_status);  // second Ctrl-C: now
}
}  // namespace

void install_stop_handlers() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool stop_requested() noexcept { return signals_seen.load() > 0; }

}  // namespace kiln
