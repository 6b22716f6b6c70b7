#include "io/interrupt_cleanup.hpp"

#include <csignal>
#include <unistd.h>

#include "core/interrupt_cleanup.hpp"

namespace pdw::io {
namespace {

void unlink_file(const char* path) { ::unlink(path); }

// Only async-signal-safe calls: unlink, sigaction, raise.
void on_interrupt(int signal) {
  for_each_file_to_clean(unlink_file);
  struct sigaction fallback = {};
  fallback.sa_handler = SIG_DFL;
  sigemptyset(&fallback.sa_mask);
  ::sigaction(signal, &fallback, nullptr);
  ::raise(signal);  // delivered when this handler returns: the exit status says "killed by SIGTERM"
}

}  // namespace

void remove_registered_files_on_interrupt() {
  struct sigaction action = {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  for (int signal : {SIGINT, SIGTERM}) {
    struct sigaction previous = {};
    ::sigaction(signal, nullptr, &previous);
    if (previous.sa_handler == SIG_IGN) continue;  // e.g. started with nohup: keep ignoring it
    ::sigaction(signal, &action, nullptr);
  }
}

}  // namespace pdw::io
