#include <unistd.h>

#include <csignal>

#include "commands.hpp"

namespace {
std::atomic<bool> g_cancel{false};

// Before a run starts (validating, planning): end at once, nothing is written yet. During a
// run, the first Ctrl-C (or SIGTERM) stops scheduling and lets running nodes return; a second
// one kills.
extern "C" void on_interrupt(int) {
  if (maic::cli::g_exit_on_interrupt.load()) {
    static const char msg[] = "maic: interrupted; nothing was run\n";
    (void)!write(2, msg, sizeof msg - 1);
    _exit(130);
  }
  g_cancel.store(true);
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}
}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  return maic::cli::main(argc, argv, g_cancel);
}
