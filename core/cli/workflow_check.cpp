#include "workflow_check.hpp"

#include <cstdlib>

namespace maic::cli {

bool check_workflow(const std::string& file, const PluginOptions& opts,
                    std::unique_ptr<Registry>& registry, Plan& plan, Diagnostics& diag) {
  Workflow wf = load_workflow(file, diag);
  if (!diag.ok()) return false;
  // A workflow's own plugin folders hold code that runs as soon as it is loaded: a workflow is a
  // file people exchange, so it may bring plugins only when the user says it is trusted.
  const char* env = std::getenv("MAIC_ALLOW_WORKFLOW_PLUGINS");
  if (!wf.plugin_path.empty() && !opts.allow_workflow_plugins && !(env && env[0] == '1')) {
    diag.error(wf.plugin_path_where,
               "plugin_path: this workflow brings its own plugin folders, whose libraries run "
               "code when loaded; trust it with --allow-workflow-plugins (or "
               "MAIC_ALLOW_WORKFLOW_PLUGINS=1), or give the folder as --plugin-path");
    return false;
  }
  const std::vector<std::filesystem::path> cli(opts.plugin_path.begin(), opts.plugin_path.end());
  registry = std::make_unique<Registry>(Registry::compose_search_path(cli, wf.plugin_path));
  plan = build_plan(std::move(wf), *registry, diag);
  return diag.ok();
}

}  // namespace maic::cli
