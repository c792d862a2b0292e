// Reading and checking a workflow against the plugins, as `maic validate` does before anything
// runs: shared by the command line (which prints the errors) and the Python module (which raises
// them), so that both refuse the same workflows with the same messages.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "registry.hpp"
#include "resolve.hpp"
#include "workflow.hpp"

namespace maic::cli {

struct PluginOptions {
  std::vector<std::string> plugin_path;  // searched first (--plugin-path)
  bool allow_workflow_plugins = false;   // load the workflow's own plugin_path
};

// Loads `file`, refuses a workflow's own plugin folders unless trusted, loads the plugins and
// builds the plan. Every error and warning goes to `diag`; false when there is an error (the
// plan is then unusable). A YAML syntax error or an unreadable file throws InputError.
bool check_workflow(const std::string& file, const PluginOptions& opts,
                    std::unique_ptr<Registry>& registry, Plan& plan, Diagnostics& diag);

}  // namespace maic::cli
