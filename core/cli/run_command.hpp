// `maic run FILE -o DIR`: its options, the checks on the output and cache folders before anything
// runs, the lock on the output folder, and (under mpirun) the split into a scheduler and workers.
#pragma once

#include <CLI/CLI.hpp>

#include <atomic>
#include <string>

#include "executor.hpp"
#include "maic/errors.hpp"
#include "resolve.hpp"

namespace maic::mpi {
class Session;
}

namespace maic::cli {

struct RunArgs {
  std::string out_dir, cache_dir;
  int jobs = 1, threads = 1;
  bool no_cache = false, quiet = false;
  CLI::Option* jobs_opt = nullptr;     // given on the command line? (mpirun picks its own)
  CLI::Option* threads_opt = nullptr;  // likewise
};

// Declares -o, -j, -t, --cache, --no-cache and -q on `run` (jobs and threads default to the cores).
void add_run_options(CLI::App* run, RunArgs& args);

// The executor's options from the command's, the cache folder defaulted as documented;
// `command_line` is recorded in the provenance.
RunOptions run_options(const RunArgs& args, const std::string& command_line);

// The run was refused before anything ran: an output or cache folder that cannot be written,
// or an output folder locked by another run. The message says which and why.
struct NotRun : Error {
  using Error::Error;
};

// Runs a checked plan in this process, as `maic run` does without mpirun: checks the folders,
// locks the output folder for the run, prints progress to stderr (`quiet`: warnings and errors
// only) and writes results.h5. Throws NotRun; a failed or interrupted run is in the outcome.
RunOutcome run_local(const Plan& plan, const RunOptions& opts, bool quiet,
                     const std::atomic<bool>& cancel);

// Runs a checked plan. `mpi` is the session when started by mpirun (null otherwise): a worker
// rank serves rank 0 until told to stop. Returns the exit status of cli::main.
int cmd_run(const Plan& plan, const RunArgs& args, int argc, char** argv, mpi::Session* mpi,
            const std::atomic<bool>& cancel);

}  // namespace maic::cli
