#include "apps/io/interruption.hpp"

#include <signal.h>
#include <unistd.h>

#include <atomic>

namespace stylet {
namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_immediate{false};

extern "C" void onInterruption(int signal_number) {
  if (g_immediate.load()) {
    const char text[] = "\nstylet: interrupted; nothing was written\n";
    [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, text, sizeof(text) - 1);
    _exit(128 + signal_number);
  }
  if (g_signal.exchange(signal_number) != 0) _exit(128 + signal_number);  // the second one is immediate
  const char text[] = "\nstylet: stopping at the next step (again to stop at once)\n";
  [[maybe_unused]] const ssize_t written = write(STDERR_FILENO, text, sizeof(text) - 1);
}

}  // namespace

void installInterruptionHandlers() {
  static bool installed = false;
  if (installed) return;
  installed = true;
  struct sigaction action {};
  action.sa_handler = &onInterruption;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking wait returns EINTR and notices the request
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

void makeInterruptionImmediate() {
  g_immediate.store(true);
  if (const int s = g_signal.load()) _exit(128 + s);  // one that came before is honoured now
}

bool interruptionRequested() { return g_signal.load() != 0; }

int interruptionExitCode() {
  const int s = g_signal.load();
  return s == 0 ? 0 : 128 + s;
}

const char* interruptionText() {
  return g_signal.load() == SIGTERM ? "interrupted by SIGTERM" : "interrupted by SIGINT";
}

}  // namespace stylet
