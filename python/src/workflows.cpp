#include "workflows.hpp"

#include <fmt/format.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "errors.hpp"
#include "run_command.hpp"
#include "workflow_check.hpp"

namespace py = pybind11;

namespace maic::python {

namespace {

// How often the waiting thread looks for a Ctrl-C: Python runs its signal handlers only in the
// main thread, and only when asked while the run holds no lock of Python's.
constexpr std::chrono::milliseconds kSignalPoll{100};

struct Checked {
  std::unique_ptr<Registry> registry;
  Plan plan;
  std::vector<std::string> warnings;
};

// The workflow checked as `maic validate` checks it; its warnings on stderr as the command prints
// them; maic.InputError with every error when it is invalid.
Checked check(const WorkflowArgs& wf) {
  cli::PluginOptions opts{wf.plugin_path, wf.allow_workflow_plugins};
  Checked c;
  Diagnostics diag;
  const bool ok = cli::check_workflow(wf.path, opts, c.registry, c.plan, diag);  // InputError
  for (const auto& w : diag.warnings) {
    c.warnings.push_back(fmt::format("{}: warning: {}", w.where.str(), w.message));
    fmt::print(stderr, "{}\n", c.warnings.back());
  }
  if (!ok) raise_input_errors(diag.errors);
  return c;
}

// Runs the plan on a thread of its own while this one, without Python's lock, waits for it and
// every kSignalPoll checks for a signal; a KeyboardInterrupt (or any exception a handler raises)
// cancels the run as Ctrl-C does `maic run`: running instances return, finished ones are saved.
// After the run, that exception is raised again.
RunOutcome run_cancellable(const Plan& plan, const RunOptions& opts, bool quiet) {
  std::atomic<bool> cancel{false};
  std::mutex mu;
  std::condition_variable cv;
  bool done = false;
  RunOutcome outcome;
  std::exception_ptr failure;
  PyObject *type = nullptr, *value = nullptr, *trace = nullptr;  // the interrupt, if any
  {
    py::gil_scoped_release unlocked;
    std::thread worker([&] {
      try {
        outcome = cli::run_local(plan, opts, quiet, cancel);
      } catch (...) {
        failure = std::current_exception();
      }
      std::lock_guard lock(mu);
      done = true;
      cv.notify_one();
    });
    std::unique_lock lock(mu);
    while (!cv.wait_for(lock, kSignalPoll, [&] { return done; })) {
      if (cancel.load()) continue;  // one interrupt cancels; the run ends when instances return
      lock.unlock();
      {
        py::gil_scoped_acquire locked;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Fetch(&type, &value, &trace);
          cancel.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (type) {
    PyErr_Restore(type, value, trace);
    throw py::error_already_set();
  }
  try {
    if (failure) std::rethrow_exception(failure);
  } catch (const cli::NotRun& e) {  // as `maic run` says it
    throw Error(std::string(e.what()) + "; nothing was run");
  }
  return outcome;
}

}  // namespace

py::dict validate(const WorkflowArgs& wf) {
  Checked c = check(wf);
  std::size_t instances = 0;
  for (const auto& n : c.plan.nodes) instances += n.instances.size();
  py::dict out;
  out["nodes"] = c.plan.nodes.size();
  out["instances"] = instances;
  out["warnings"] = c.warnings;
  return out;
}

py::dict run(const WorkflowArgs& wf, const RunSettings& s) {
  Checked c = check(wf);
  cli::RunArgs args;
  args.out_dir = s.out;
  args.cache_dir = s.cache;
  args.jobs = s.jobs;
  args.threads = s.threads;
  args.no_cache = s.no_cache;
  const RunOptions opts = cli::run_options(args, s.command_line);
  const RunOutcome outcome = run_cancellable(c.plan, opts, s.quiet);
  py::dict out;
  out["exit_code"] = outcome.exit_code;
  out["results"] = outcome.results.string();
  out["summary"] = outcome.summary;
  out["produced"] = outcome.produced;
  return out;
}

}  // namespace maic::python
