// maic.validate and maic.run: the code path of `maic validate` and `maic run` (without mpirun),
// with errors raised as Python exceptions instead of printed, and Ctrl-C as KeyboardInterrupt.
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <vector>

namespace maic::python {

struct WorkflowArgs {
  std::string path;
  std::vector<std::string> plugin_path;
  bool allow_workflow_plugins = false;
};

// {"nodes": n, "instances": m, "warnings": [...]}; maic.InputError when invalid.
pybind11::dict validate(const WorkflowArgs& wf);

struct RunSettings {
  std::string out, cache;  // cache: empty for the default (as `maic run`)
  int jobs = 1, threads = 1;
  bool no_cache = false, quiet = false;
  std::string command_line;  // for the provenance
};

// Runs the workflow into `out`: {"exit_code", "results", "summary", "produced"}. Raises
// maic.InputError (invalid, nothing ran), maic.Error (the output or cache folder unusable,
// nothing ran), or KeyboardInterrupt after a Ctrl-C has cancelled the run and the finished
// nodes are saved.
pybind11::dict run(const WorkflowArgs& wf, const RunSettings& settings);

}  // namespace maic::python
