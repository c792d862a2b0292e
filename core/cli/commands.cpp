#include "commands.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <ranges>
#include <thread>

#include "executor.hpp"
#include "graph.hpp"
#include "hdf5_store.hpp"
#include "maic/suggest.hpp"
#include "maic/version.hpp"
#include "plugins_command.hpp"
#include "registry.hpp"
#include "report_command.hpp"
#include "resolve.hpp"
#include "seal.hpp"
#include "show_command.hpp"
#ifdef MAIC_WITH_MPI
#include "mpi_pool.hpp"
#endif
#include "workflow.hpp"

namespace fs = std::filesystem;

namespace maic::cli {

namespace {

struct Common {
  std::vector<std::string> plugin_path;
  bool allow_workflow_plugins = false;
};

std::vector<fs::path> as_paths(const std::vector<std::string>& v) {
  return {v.begin(), v.end()};
}

void print_diagnostics(const Diagnostics& d) {
  for (const auto& w : d.warnings)
    fmt::print(stderr, "{}\n", fmt::format("{}: warning: {}", w.where.str(), w.message));
  for (const auto& e : d.errors) fmt::print(stderr, "{}\n", e.formatted());
}

// Loads and checks a workflow. Returns false (after printing every error) when it is invalid.
bool load_plan(const std::string& file, const Common& common, std::unique_ptr<Registry>& registry,
               Plan& plan, bool print = true) {
  Diagnostics diag;
  Workflow wf;
  try {
    wf = load_workflow(file, diag);
  } catch (const InputError& e) {
    if (print) fmt::print(stderr, "{}\n", e.formatted());
    return false;
  }
  if (!diag.ok()) {
    if (print) print_diagnostics(diag);
    if (print) fmt::print(stderr, "{} error(s); nothing was run\n", diag.errors.size());
    return false;
  }
  // A workflow's own plugin folders hold code that runs as soon as it is loaded: a workflow is a
  // file people exchange, so it may bring plugins only when the user says it is trusted.
  const char* env = std::getenv("MAIC_ALLOW_WORKFLOW_PLUGINS");
  if (!wf.plugin_path.empty() && !common.allow_workflow_plugins && !(env && env[0] == '1')) {
    if (print)
      fmt::print(stderr,
                 "{}: error: plugin_path: this workflow brings its own plugin folders, whose "
                 "libraries run code when loaded; trust it with --allow-workflow-plugins (or "
                 "MAIC_ALLOW_WORKFLOW_PLUGINS=1), or give the folder as --plugin-path\n"
                 "1 error(s); nothing was run\n",
                 wf.plugin_path_where.str());
    return false;
  }
  registry = std::make_unique<Registry>(
      Registry::compose_search_path(as_paths(common.plugin_path), wf.plugin_path));
  plan = build_plan(std::move(wf), *registry, diag);
  if (print) print_diagnostics(diag);
  if (!diag.ok()) {
    if (print) fmt::print(stderr, "{} error(s); nothing was run\n", diag.errors.size());
    return false;
  }
  return true;
}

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

}  // namespace

std::atomic<bool> g_exit_on_interrupt{true};

namespace {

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

}  // namespace

int main(int argc, char** argv, const std::atomic<bool>& cancel) {
#ifdef MAIC_WITH_MPI
  mpi::Session mpi_session(argc, argv);  // only when started by mpirun
#endif
  CLI::App app{"maic: multiscale prediction of dry particle coating (MAIC)", "maic"};
  app.set_version_flag("--version", std::string("maic ") + MAIC_VERSION_STRING);
  app.require_subcommand(1);
  Common common;
  auto add_plugin_path = [&](CLI::App* sub) {
    sub->add_option("--plugin-path", common.plugin_path,
                    "Directory searched for plugin libraries first (repeatable)");
    sub->add_flag("--allow-workflow-plugins", common.allow_workflow_plugins,
                  "Load plugins from the workflow's own plugin_path (their code runs)");
  };

  std::string file, out_dir, cache_dir;
  int jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  int threads = jobs;
  bool no_cache = false, quiet = false;

  auto* run = app.add_subcommand("run", "Validate and run a workflow, writing DIR/results.h5");
  run->add_option("file", file, "Workflow YAML file")->required()->check(CLI::ExistingFile);
  run->add_option("-o,--output", out_dir, "Output directory (created)")->required();
  auto* jobs_opt =
      run->add_option("-j,--jobs", jobs,
                      "Node instances run at the same time (default: cores; under mpirun: the "
                      "worker ranks)")
          ->check(CLI::Range(1, 1024));
  auto* threads_opt =
      run->add_option("-t,--threads", threads,
                      "Cores shared among running instances (default: cores; under mpirun: "
                      "workers x OMP_NUM_THREADS)")
          ->check(CLI::Range(1, 4096));
  run->add_option("--cache", cache_dir,
                  "Cache directory (default: $MAIC_CACHE, else $XDG_CACHE_HOME/maic, else "
                  "~/.cache/maic: one cache for every output folder)");
  run->add_flag("--no-cache", no_cache, "Rerun every node and do not store outputs");
  run->add_flag("-q,--quiet", quiet, "Only warnings, errors and the final summary");
  add_plugin_path(run);

  auto* validate = app.add_subcommand("validate", "Check a workflow without running anything");
  validate->add_option("file", file, "Workflow YAML file")->required()->check(CLI::ExistingFile);
  add_plugin_path(validate);

  auto* graph = app.add_subcommand("graph", "Print a workflow's DAG as Graphviz dot");
  graph->add_option("file", file, "Workflow YAML file")->required()->check(CLI::ExistingFile);
  add_plugin_path(graph);

  std::string show;
  auto* plugins = app.add_subcommand("plugins", "List plugin components, or `plugins show NAME`");
  add_plugin_path(plugins);
  auto* show_cmd = plugins->add_subcommand("show", "Parameters and ports of one component");
  show_cmd->add_option("name", show, "Component name, e.g. io.read_csv")->required();
  add_plugin_path(show_cmd);

  ShowOptions show_opts;
  auto* show_sub = app.add_subcommand(
      "show", "Print the outputs in DIR/results.h5: every port, a node's, or one NODE.PORT");
  show_sub->add_option("dir", show_opts.dir, "Output directory of `maic run`")->required();
  show_sub->add_option("what", show_opts.what,
                       "NODE or NODE.PORT, one or more (default: list every port)");
  show_sub->add_option("-n,--rows", show_opts.rows, "Table rows to print (default 20)");
  show_sub->add_flag("--csv", show_opts.csv,
                     "Print as CSV: every row, full precision, a 'name[unit]' header and a "
                     "'# NODE.PORT' line before each");

  std::string seal_dir;
  auto* seal_sub = app.add_subcommand(
      "seal", "Rewrite the checksum of DIR/results.h5 after changing it on purpose (with h5py)");
  seal_sub->add_option("dir", seal_dir, "Output directory of `maic run`")->required();

  ReportOptions report_opts;
  auto* report = app.add_subcommand(
      "report", "Plot DIR/results.h5 into PNGs and an HTML page (default DIR/report/index.html)");
  report->add_option("dir", report_opts.dir, "Output directory of `maic run` (holds results.h5)")
      ->required();
  report->add_option("-o,--output", report_opts.output,
                     "Directory for the page and its plots (default: DIR/report)");
  report->add_option("--python", report_opts.python,
                     "Python 3 to run the report with (default: MAIC_PYTHON, else the first "
                     "python3 that has matplotlib and h5py)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    if (plugins->parsed()) return cmd_plugins(as_paths(common.plugin_path), show);
    if (report->parsed()) {
      g_exit_on_interrupt.store(false);  // the report passes the interrupt on to its Python
      return cmd_report(report_opts, cancel);
    }
    if (show_sub->parsed()) return cmd_show(show_opts);
    if (seal_sub->parsed()) {
      const fs::path results = fs::path(seal_dir) / "results.h5";
      try {
        h5::reseal_file(results);
      } catch (const Error& e) {  // a file it cannot seal is bad input, as in `maic show`
        fmt::print(stderr, "error: {}\n", e.what());
        return 2;
      }
      fmt::print("{}: checksum rewritten\n", results.string());
      return 0;
    }

    std::unique_ptr<Registry> registry;
    Plan plan;
    bool worker = false;
#ifdef MAIC_WITH_MPI
    worker = mpi_session.active() && mpi_session.rank() > 0 && run->parsed();
#endif
    if (!load_plan(file, common, registry, plan, !worker)) return 2;
    if (validate->parsed()) {
      std::size_t instances = 0;
      for (const auto& n : plan.nodes) instances += n.instances.size();
      fmt::print("{}: ok ({} nodes, {} instances)\n", file, plan.nodes.size(), instances);
      return 0;
    }
    if (graph->parsed()) {
      fmt::print("{}", plan_to_dot(plan));
      return 0;
    }
    RunOptions opts;
    opts.out_dir = out_dir;
    opts.cache_dir = cache_dir.empty() ? default_cache_dir(out_dir) : fs::path(cache_dir);
    opts.use_cache = !no_cache;
    opts.jobs = jobs;
    opts.threads = threads;
    for (int i = 0; i < argc; ++i) opts.command_line += (i ? " " : "") + std::string(argv[i]);
#ifdef MAIC_WITH_MPI
    // Under mpirun: the workers run instances, rank 0 schedules them and writes results.h5.
    std::unique_ptr<mpi::Pool> pool;
    if (mpi_session.active()) {
      if (worker) {
        fs::create_directories(out_dir);  // for side files (trajectories) on this rank's disk
        g_exit_on_interrupt.store(false);
        return mpi::worker_loop(plan, out_dir, cancel);
      }
      const int workers = mpi_session.size() - 1;
      const char* omp = std::getenv("OMP_NUM_THREADS");
      const int per_rank = omp ? std::max(1, std::atoi(omp)) : 1;
      if (jobs_opt->count() == 0) opts.jobs = workers;
      if (threads_opt->count() == 0) opts.threads = opts.jobs * per_rank;
      pool = std::make_unique<mpi::Pool>(mpi_session.size());
      opts.remote = [&](const RemoteTask& t) { return pool->run(plan, t); };
      opts.mpi_layout = fmt::format(
          "{} ranks: rank 0 schedules and writes results.h5, ranks 1-{} run node instances",
          mpi_session.size(), workers);
    }
#else
    (void)jobs_opt;
    (void)threads_opt;
#endif
    // An output or cache folder that cannot be written is found before anything runs, not
    // when the results are written (issue 16: the whole DAG ran, then nothing was kept).
    for (const fs::path& dir : {opts.out_dir, opts.cache_dir}) {
      if (const std::string why = writable_dir(dir); !why.empty()) {
        // the default cache lives outside the output folder: say how to move or skip it
        const bool cache = dir == opts.cache_dir && dir != opts.out_dir;
        fmt::print(stderr, "error: {}{}; nothing was run\n", why,
                   cache ? " (the cache: move it with --cache DIR or MAIC_CACHE, or run with "
                           "--no-cache)"
                         : "");
        return 2;
      }
      if (!opts.use_cache) break;
    }
    // One run at a time per output folder (issue 16: two workflows run into one folder both
    // exited 0 and one results.h5 was lost). The lock goes with the process, however it ends.
    OutputLock lock(opts.out_dir);
    if (!lock.error.empty()) {
      fmt::print(stderr, "error: {}; nothing was run\n", lock.error);
      return 2;
    }
    Progress progress(stderr, isatty(fileno(stderr)) != 0, quiet);
    g_exit_on_interrupt.store(false);
    if (cancel.load()) return 130;
    RunOutcome outcome = execute(plan, opts, progress, cancel);
    for (const auto& line : outcome.produced) fmt::print("  {}\n", line);
    if (!outcome.summary.empty()) fmt::print(stderr, "{}\n", outcome.summary);
    if (!outcome.results.empty()) fmt::print("results: {}\n", outcome.results.string());
    if (opts.use_cache && !quiet) fmt::print("cache: {}\n", opts.cache_dir.string());
    return outcome.exit_code;
  } catch (const InputError& e) {
    fmt::print(stderr, "{}\n", e.formatted());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace maic::cli
