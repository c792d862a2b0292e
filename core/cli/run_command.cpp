#include "run_command.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string_view>
#include <thread>

#include "commands.hpp"
#include "executor.hpp"
#ifdef MAIC_WITH_MPI
#include "mpi_pool.hpp"
#endif

namespace fs = std::filesystem;

namespace maic::cli {

namespace {

// Where a run keeps its cache unless --cache says: one folder for every output folder, so that
// a new -o reuses what an earlier run finished (the entries are keyed by content, not by folder).
// $MAIC_CACHE, else $XDG_CACHE_HOME/maic, else $HOME/.cache/maic; DIR/.cache without a home.
fs::path default_cache_dir(const fs::path& out_dir) {
  for (const char* var : {"MAIC_CACHE", "XDG_CACHE_HOME", "HOME"}) {
    const char* v = std::getenv(var);
    if (!v || !*v) continue;
    const fs::path base(v);
    if (std::string_view(var) == "MAIC_CACHE") return base;
    return std::string_view(var) == "HOME" ? base / ".cache" / "maic" : base / "maic";
  }
  return out_dir / ".cache";
}

// Empty when `dir` exists (created if need be) and a file can be made in it; else why not.
std::string writable_dir(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fmt::format("cannot create the folder '{}': {}", dir.string(), ec.message());
  const fs::path probe = dir / fmt::format(".maic-write-test-{}", static_cast<long>(getpid()));
  {
    std::ofstream f(probe);
    if (!(f << "x") || !(f.flush())) {
      fs::remove(probe, ec);
      return fmt::format("cannot write in the folder '{}'", dir.string());
    }
  }
  fs::remove(probe, ec);
  return {};
}

// An output or cache folder that cannot be written is found before anything runs, not when the
// results are written (issue 16: the whole DAG ran, then nothing was kept). Empty, or why not.
std::string folders_problem(const RunOptions& opts) {
  for (const fs::path& dir : {opts.out_dir, opts.cache_dir}) {
    if (const std::string why = writable_dir(dir); !why.empty()) {
      // the default cache lives outside the output folder: say how to move or skip it
      const bool cache = dir == opts.cache_dir && dir != opts.out_dir;
      return why + (cache ? " (the cache: move it with --cache DIR or MAIC_CACHE, or run with "
                            "--no-cache)"
                          : "");
    }
    if (!opts.use_cache) break;
  }
  return {};
}

// An exclusive lock on DIR/.maic-lock (flock: released by the kernel when the process ends,
// so a killed run never leaves the folder locked); the file holds the holder's pid.
struct OutputLock {
  int fd = -1;
  std::string error;
  explicit OutputLock(const fs::path& dir) {
    const fs::path file = dir / ".maic-lock";
    fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      error = fmt::format("cannot open '{}'", file.string());
      return;
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      char buf[32] = {};
      const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
      error = fmt::format(
          "the output folder '{}' is in use by another maic run{}", dir.string(),
          n > 0 ? fmt::format(" (pid {})", std::string(buf, static_cast<std::size_t>(n))) : "");
      ::close(fd);
      fd = -1;
      return;
    }
    const std::string pid = std::to_string(static_cast<long>(getpid()));
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) < 0) {
      // the pid is for the message of a second run only: the lock holds without it
    }
  }
  ~OutputLock() {
    if (fd >= 0) ::close(fd);
  }
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
};

// Writes results.h5 and prints what it made. Exit status as cli::main.
int execute_locked(const Plan& plan, const RunOptions& opts, bool quiet,
                   const std::atomic<bool>& cancel) {
  RunOutcome outcome;
  try {
    outcome = run_local(plan, opts, quiet, cancel);
  } catch (const NotRun& e) {
    fmt::print(stderr, "error: {}; nothing was run\n", e.what());
    return 2;
  }
  for (const auto& line : outcome.produced) fmt::print("  {}\n", line);
  if (!outcome.summary.empty()) fmt::print(stderr, "{}\n", outcome.summary);
  if (!outcome.results.empty()) fmt::print("results: {}\n", outcome.results.string());
  if (opts.use_cache && !quiet) fmt::print("cache: {}\n", opts.cache_dir.string());
  return outcome.exit_code;
}

}  // namespace

RunOptions run_options(const RunArgs& args, const std::string& command_line) {
  RunOptions opts;
  opts.out_dir = args.out_dir;
  opts.cache_dir =
      args.cache_dir.empty() ? default_cache_dir(args.out_dir) : fs::path(args.cache_dir);
  opts.use_cache = !args.no_cache;
  opts.jobs = args.jobs;
  opts.threads = args.threads;
  opts.command_line = command_line;
  return opts;
}

RunOutcome run_local(const Plan& plan, const RunOptions& opts, bool quiet,
                     const std::atomic<bool>& cancel) {
  if (const std::string why = ranks_problem(plan, opts.mpi_workers); !why.empty())
    throw NotRun(why);
  if (const std::string why = folders_problem(opts); !why.empty()) throw NotRun(why);
  // One run at a time per output folder (issue 16: two workflows run into one folder both
  // exited 0 and one results.h5 was lost). The lock goes with the process, however it ends.
  OutputLock lock(opts.out_dir);
  if (!lock.error.empty()) throw NotRun(lock.error);
  Progress progress(stderr, isatty(fileno(stderr)) != 0, quiet);
  g_exit_on_interrupt.store(false);
  if (cancel.load()) {
    RunOutcome outcome;
    outcome.exit_code = 130;
    return outcome;
  }
  return execute(plan, opts, progress, cancel);
}

void add_run_options(CLI::App* run, RunArgs& args) {
  args.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  args.threads = args.jobs;
  run->add_option("-o,--output", args.out_dir, "Output directory (created)")->required();
  args.jobs_opt =
      run->add_option("-j,--jobs", args.jobs,
                      "Node instances run at the same time (default: cores; under mpirun: the "
                      "worker ranks)")
          ->check(CLI::Range(1, 1024));
  args.threads_opt =
      run->add_option("-t,--threads", args.threads,
                      "Cores shared among running instances (default: cores; under mpirun: "
                      "workers x OMP_NUM_THREADS)")
          ->check(CLI::Range(1, 4096));
  run->add_option("--cache", args.cache_dir,
                  "Cache directory (default: $MAIC_CACHE, else $XDG_CACHE_HOME/maic, else "
                  "~/.cache/maic: one cache for every output folder)");
  run->add_flag("--no-cache", args.no_cache, "Rerun every node and do not store outputs");
  run->add_flag("-q,--quiet", args.quiet, "Only warnings, errors and the final summary");
}

int cmd_run(const Plan& plan, const RunArgs& args, int argc, char** argv,
            [[maybe_unused]] mpi::Session* mpi, const std::atomic<bool>& cancel) {
  std::string command_line;
  for (int i = 0; i < argc; ++i) command_line += (i ? " " : "") + std::string(argv[i]);
  RunOptions opts = run_options(args, command_line);
#ifdef MAIC_WITH_MPI
  // Under mpirun: the workers run instances, rank 0 schedules them and writes results.h5.
  std::unique_ptr<mpi::Pool> pool;
  if (mpi && mpi->active()) {
    if (mpi->rank() > 0) {
      fs::create_directories(args.out_dir);  // for side files (trajectories) on this rank's disk
      g_exit_on_interrupt.store(false);
      return mpi::worker_loop(plan, args.out_dir, cancel);
    }
    const int workers = mpi->size() - 1;
    const char* omp = std::getenv("OMP_NUM_THREADS");
    const int per_rank = omp ? std::max(1, std::atoi(omp)) : 1;
    if (args.jobs_opt->count() == 0) opts.jobs = workers;
    if (args.threads_opt->count() == 0) opts.threads = opts.jobs * per_rank;
    pool = std::make_unique<mpi::Pool>(mpi->size());
    opts.remote = [&](const RemoteTask& t) { return pool->run(plan, t); };
    opts.mpi_workers = workers;
    opts.mpi_layout = fmt::format(
        "{} ranks: rank 0 schedules and writes results.h5, ranks 1-{} run node instances",
        mpi->size(), workers);
  } else if (mpi && mpi->initialised()) {  // mpirun -np 1: MPI-parallel components on one rank
    opts.local_comm = mpi::self_communicator();
  }
#endif
  return execute_locked(plan, opts, args.quiet, cancel);
}

}  // namespace maic::cli
