// The maic command's subcommands, callable in-process.
#pragma once

#include <atomic>

namespace maic::cli {

// Parses the command line and runs the subcommand. Exit status: 0 ok, 1 a node failed (or an
// error at run time), 2 invalid input (nothing ran), 130 interrupted.
int main(int argc, char** argv, const std::atomic<bool>& cancel);

// While true, an interrupt (SIGINT, SIGTERM) ends the process at once with status 130: nothing
// has been written yet (parsing, loading plugins, validating). main() clears it when a run
// starts, from which point the interrupt is the graceful `cancel` (running nodes return, finished
// ones are kept). Lock-free, so that the signal handler may read it.
extern std::atomic<bool> g_exit_on_interrupt;

}  // namespace maic::cli
