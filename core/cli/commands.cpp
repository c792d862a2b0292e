#include "commands.hpp"

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <ranges>

#include "executor.hpp"
#include "graph.hpp"
#include "hdf5_store.hpp"
#include "maic/suggest.hpp"
#include "maic/version.hpp"
#include "plugins_command.hpp"
#include "registry.hpp"
#include "report_command.hpp"
#include "resolve.hpp"
#include "run_command.hpp"
#include "seal.hpp"
#include "show_command.hpp"
#ifdef MAIC_WITH_MPI
#include "mpi_pool.hpp"
#endif
#include "workflow.hpp"
#include "workflow_check.hpp"

namespace fs = std::filesystem;

namespace maic::cli {

namespace {

using Common = PluginOptions;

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
  bool ok = false;
  try {
    ok = check_workflow(file, common, registry, plan, diag);
  } catch (const InputError& e) {
    if (print) fmt::print(stderr, "{}\n", e.formatted());
    return false;
  }
  if (print) print_diagnostics(diag);
  if (!ok && print) fmt::print(stderr, "{} error(s); nothing was run\n", diag.errors.size());
  return ok;
}

}  // namespace

std::atomic<bool> g_exit_on_interrupt{true};

namespace {

// Everything the command line sets, and which subcommand it chose.
struct Args {
  Common common;
  std::string file;  // the workflow of run, validate and graph
  RunArgs run;
  std::string component;  // plugins show NAME
  ShowOptions show;
  std::string seal_dir;
  ReportOptions report;
  CLI::App *run_cmd = nullptr, *validate_cmd = nullptr, *graph_cmd = nullptr;
  CLI::App *plugins_cmd = nullptr, *show_cmd = nullptr, *seal_cmd = nullptr, *report_cmd = nullptr;
};

void add_plugin_path(CLI::App* sub, Common& common) {
  sub->add_option("--plugin-path", common.plugin_path,
                  "Directory searched for plugin libraries first (repeatable)");
  sub->add_flag("--allow-workflow-plugins", common.allow_workflow_plugins,
                "Load plugins from the workflow's own plugin_path (their code runs)");
}

// run, validate, graph and plugins: the subcommands that read a workflow or load plugins.
void declare_workflow_commands(CLI::App& app, Args& a) {
  a.run_cmd = app.add_subcommand("run", "Validate and run a workflow, writing DIR/results.h5");
  a.validate_cmd = app.add_subcommand("validate", "Check a workflow without running anything");
  a.graph_cmd = app.add_subcommand("graph", "Print a workflow's DAG as Graphviz dot");
  for (CLI::App* sub : {a.run_cmd, a.validate_cmd, a.graph_cmd})
    sub->add_option("file", a.file, "Workflow YAML file")->required()->check(CLI::ExistingFile);
  add_run_options(a.run_cmd, a.run);
  a.plugins_cmd = app.add_subcommand("plugins", "List plugin components, or `plugins show NAME`");
  auto* show_component =
      a.plugins_cmd->add_subcommand("show", "Parameters and ports of one component");
  show_component->add_option("name", a.component, "Component name, e.g. io.read_csv")->required();
  for (CLI::App* sub : {a.run_cmd, a.validate_cmd, a.graph_cmd, a.plugins_cmd, show_component})
    add_plugin_path(sub, a.common);
}

// show, seal and report: the subcommands that read a finished run's results.h5.
void declare_result_commands(CLI::App& app, Args& a) {
  a.show_cmd = app.add_subcommand(
      "show", "Print the outputs in DIR/results.h5: every port, a node's, or one NODE.PORT");
  a.show_cmd->add_option("dir", a.show.dir, "Output directory of `maic run`")->required();
  a.show_cmd->add_option("what", a.show.what,
                         "NODE or NODE.PORT, one or more (default: list every port)");
  a.show_cmd->add_option("-n,--rows", a.show.rows, "Table rows to print (default 20)");
  a.show_cmd->add_flag("--csv", a.show.csv,
                       "Print as CSV: every row, full precision, a 'name[unit]' header and a "
                       "'# NODE.PORT' line before each");
  a.seal_cmd = app.add_subcommand(
      "seal", "Rewrite the checksum of DIR/results.h5 after changing it on purpose (with h5py)");
  a.seal_cmd->add_option("dir", a.seal_dir, "Output directory of `maic run`")->required();
  a.report_cmd = app.add_subcommand(
      "report", "Plot DIR/results.h5 into PNGs and an HTML page (default DIR/report/index.html)");
  a.report_cmd->add_option("dir", a.report.dir, "Output directory of `maic run` (holds results.h5)")
      ->required();
  a.report_cmd->add_option("-o,--output", a.report.output,
                           "Directory for the page and its plots (default: DIR/report)");
  a.report_cmd->add_option("--python", a.report.python,
                           "Python 3 to run the report with (default: MAIC_PYTHON, else the "
                           "first python3 that has matplotlib and h5py)");
}

int cmd_seal(const std::string& dir) {
  const fs::path results = fs::path(dir) / "results.h5";
  try {
    h5::reseal_file(results);
  } catch (const Error& e) {  // a file it cannot seal is bad input, as in `maic show`
    fmt::print(stderr, "error: {}\n", e.what());
    return 2;
  }
  fmt::print("{}: checksum rewritten\n", results.string());
  return 0;
}

// validate, graph or run: each loads and checks the workflow first.
int cmd_workflow(const Args& a, int argc, char** argv, mpi::Session* mpi,
                 const std::atomic<bool>& cancel) {
  std::unique_ptr<Registry> registry;
  Plan plan;
  // a worker rank keeps quiet: rank 0 prints the workflow's errors and warnings once
  bool worker = false;
#ifdef MAIC_WITH_MPI
  worker = mpi && mpi->active() && mpi->rank() > 0 && a.run_cmd->parsed();
#endif
  if (!load_plan(a.file, a.common, registry, plan, !worker)) return 2;
  if (a.validate_cmd->parsed()) {
    std::size_t instances = 0;
    for (const auto& n : plan.nodes) instances += n.instances.size();
    fmt::print("{}: ok ({} nodes, {} instances)\n", a.file, plan.nodes.size(), instances);
    return 0;
  }
  if (a.graph_cmd->parsed()) {
    fmt::print("{}", plan_to_dot(plan));
    return 0;
  }
  return cmd_run(plan, a.run, argc, argv, mpi, cancel);
}

int dispatch(const Args& a, int argc, char** argv, mpi::Session* mpi,
             const std::atomic<bool>& cancel) {
  if (a.plugins_cmd->parsed()) return cmd_plugins(as_paths(a.common.plugin_path), a.component);
  if (a.report_cmd->parsed()) {
    g_exit_on_interrupt.store(false);  // the report passes the interrupt on to its Python
    return cmd_report(a.report, cancel);
  }
  if (a.show_cmd->parsed()) return cmd_show(a.show);
  if (a.seal_cmd->parsed()) return cmd_seal(a.seal_dir);
  return cmd_workflow(a, argc, argv, mpi, cancel);
}

}  // namespace

int main(int argc, char** argv, const std::atomic<bool>& cancel) {
  mpi::Session* mpi = nullptr;
#ifdef MAIC_WITH_MPI
  mpi::Session mpi_session(argc, argv);  // only when started by mpirun
  mpi = &mpi_session;
#endif
  CLI::App app{"maic: multiscale prediction of dry particle coating (MAIC)", "maic"};
  app.set_version_flag("--version", std::string("maic ") + MAIC_VERSION_STRING);
  app.require_subcommand(1);
  Args args;
  declare_workflow_commands(app, args);
  declare_result_commands(app, args);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    return dispatch(args, argc, argv, mpi, cancel);
  } catch (const InputError& e) {
    fmt::print(stderr, "{}\n", e.formatted());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "error: {}\n", e.what());
    return 1;
  }
}

}  // namespace maic::cli
