#include "executor.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdlib>
#include <ctime>
#include <map>

#include "execution.hpp"
#include "hdf5_store.hpp"

namespace fs = std::filesystem;

namespace maic {

namespace {

std::string iso_now() {
  std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

std::string host_name() {
  char buf[256] = {};
  gethostname(buf, sizeof buf - 1);
  return buf;
}

}  // namespace

// A run killed while writing results.h5 (kill -9, a power cut) leaves results.h5.tmp-<pid>
// behind: removed here when that process no longer exists (issue 16: 15-28 MB left forever).
static void remove_stale_temporaries(const fs::path& out_dir) {
  std::error_code ec;
  const std::string prefix = "results.h5.tmp-";
  for (const auto& e : fs::directory_iterator(out_dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string digits = name.substr(prefix.size());
    if (digits.empty() || !std::all_of(digits.begin(), digits.end(), ::isdigit)) continue;
    const long pid = std::strtol(digits.c_str(), nullptr, 10);
    if (pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH)
      fs::remove(e.path(), ec);
  }
}

std::vector<int> threads_per_node(const Plan& plan, int jobs, int threads) {
  std::map<int, std::size_t> width;
  for (const auto& n : plan.nodes) width[n.level] += std::max<std::size_t>(1, n.instances.size());
  std::vector<int> out;
  for (const auto& n : plan.nodes) {
    std::size_t concurrent = std::min<std::size_t>(std::max(1, jobs), width[n.level]);
    out.push_back(std::max(1, threads / static_cast<int>(std::max<std::size_t>(1, concurrent))));
  }
  return out;
}

int node_ranks(const PlanNode& node, int mpi_workers) {
  if (!node.ref.component || !node.ref.component->mpi_parallel) return 1;
  return node.decl.ranks > 0 ? node.decl.ranks : std::max(1, mpi_workers);
}

std::string ranks_problem(const Plan& plan, int mpi_workers) {
  for (const PlanNode& node : plan.nodes) {
    const int k = node.decl.ranks;
    if (k <= std::max(1, mpi_workers)) continue;
    const std::string at = node.decl.ranks_where.str();
    if (mpi_workers == 0)
      return fmt::format(
          "{}: node '{}' asks for ranks: {}, which needs `mpirun -np {} maic run` "
          "or more (one rank schedules, {} run the node); this run has no worker "
          "ranks: run it under such an mpirun, or lower 'ranks' to 1",
          at, node.name(), k, k + 1, k);
    return fmt::format(
        "{}: node '{}' asks for ranks: {}, more than the {} worker rank{} of "
        "this run (mpirun -np {}: rank 0 schedules); run with mpirun -np {} or "
        "more, or lower 'ranks' to at most {}",
        at, node.name(), k, mpi_workers, mpi_workers == 1 ? "" : "s", mpi_workers + 1, k + 1,
        mpi_workers);
  }
  return {};
}

namespace {

// A node's provenance: its component and library, parameters, sweep, seeds and cache keys.
h5::NodeRecord node_record(const Plan& plan, std::size_t v, const NodeRun& r, int threads,
                           int ranks) {
  const PlanNode& node = plan.nodes[v];
  h5::NodeRecord rec;
  rec.node = node.name();
  rec.component = node.decl.plugin;
  rec.component_version = node.ref.component->version;
  rec.library_path = node.ref.library->path.string();
  rec.library_version = node.ref.library->library->version;
  rec.library_hash = node.ref.library->hash;
  rec.instances = static_cast<int>(node.instances.size());
  rec.distinct_instances = static_cast<int>(
      node.same_as.empty()
          ? node.instances.size()
          : static_cast<std::size_t>(
                std::count_if(node.same_as.begin(), node.same_as.end(),
                              [i = std::size_t{0}](std::size_t j) mutable { return j == i++; })));
  rec.threads = threads;
  rec.ranks = ranks;
  rec.wall_seconds = r.seconds;
  rec.warnings = r.warnings();
  rec.error = r.error;
  for (std::size_t i = 0; i < r.keys.size(); ++i)
    if (!r.keys[i].empty())
      rec.runs.push_back({static_cast<int>(i), r.seeds[i], r.keys[i], r.ranks[i]});
  const auto own_sweep = node.sweep_names.begin() + static_cast<std::ptrdiff_t>(node.own_sweep);
  for (const auto& [k, val] : node.instances.front().all()) {
    if (std::find(own_sweep, node.sweep_names.end(), k) != node.sweep_names.end()) continue;
    rec.params.emplace_back(k, val);
    if (const std::string& from = node.instances.front().origin(k); !from.empty())
      rec.param_origins[k] = from;
  }
  for (const auto& spec : node.ref.component->params)
    if (spec.type == ParamType::Real) rec.param_units[spec.name] = spec.dimension.si_unit();
  if (node.foreach != kNoNode) rec.foreach = plan.nodes[node.foreach].name();
  for (const PlanInput& in : node.inputs)
    if (in.stride == 0 && plan.nodes[in.source].instances.size() > 1)
      rec.joined.push_back(fmt::format("{} <- {}.{} ({} instances)", in.port,
                                       plan.nodes[in.source].name(), in.source_port,
                                       plan.nodes[in.source].instances.size()));
  for (std::size_t a = 0; a < node.sweep_names.size(); ++a) {
    Value::List values;
    for (const auto& point : node.sweep_point) values.push_back(point[a]);
    rec.sweep.emplace_back(node.sweep_names[a], Value(std::move(values)));
    // An inherited parameter's unit is its own node's, whatever this component calls the name.
    if (node.sweep_specs[a]->type == ParamType::Real)
      rec.sweep_units[node.sweep_names[a]] = node.sweep_specs[a]->dimension.si_unit();
  }
  return rec;
}

// What became of each node, for the summary.
struct Tally {
  std::map<std::string, h5::DatumMap> outputs;  // the finished nodes'
  std::vector<std::string> failed, skipped, not_run;
};

// The node's status in the provenance; a finished node's outputs move into the tally.
std::string settle(const PlanNode& node, NodeRun& r, Tally& tally) {
  switch (r.state) {
    case NodeState::Done:
      tally.outputs[node.name()] = std::move(r.outputs);
      return r.any_ran ? "ran" : "reused";
    case NodeState::Failed:
      tally.failed.push_back(fmt::format("'{}' ({}): {}", node.name(), node.decl.plugin, r.error));
      return "failed";
    case NodeState::Cancelled:
      tally.not_run.push_back(node.name());
      return "cancelled";
    case NodeState::Skipped:
      tally.skipped.push_back(node.name());
      tally.not_run.push_back(node.name());
      return "skipped";
    default:
      tally.not_run.push_back(node.name());
      return "not run";
  }
}

void fill_run_record(h5::RunRecord& record, const Plan& plan, const RunOptions& opts,
                     const std::string& status) {
  record.status = status;
  record.workflow_text = plan.workflow.text;
  record.workflow_path = plan.workflow.file.string();
  record.workflow_name = plan.workflow.name;
  record.core_version = MAIC_VERSION_STRING;
  record.git_commit = MAIC_GIT_COMMIT;
  record.host = host_name();
  record.command_line = opts.command_line;
  record.seed = plan.workflow.seed;
  record.jobs = opts.jobs;
  record.threads = opts.threads;
  record.mpi_layout = opts.mpi_layout;
  record.end_time = iso_now();
}

// One line per output of the final nodes (of every node in a workflow of up to 20).
std::vector<std::string> produced_lines(const Plan& plan, const Tally& tally) {
  std::vector<std::string> out;
  const bool sinks_only = plan.nodes.size() > 20;
  for (std::size_t v : plan.order) {
    auto it = tally.outputs.find(plan.nodes[v].name());
    if (it == tally.outputs.end() || (sinks_only && !plan.succs[v].empty())) continue;
    for (const auto& [port, d] : it->second) {
      if (const auto* s = std::get_if<Scalar>(&d))
        out.push_back(fmt::format("{}.{} = {:.6g}{}", it->first, port, s->value,
                                  s->unit == "1" ? "" : " " + s->unit));
      else
        out.push_back(fmt::format("{}.{}: table, {} rows x {} columns", it->first, port,
                                  std::get<Table>(d).rows(), std::get<Table>(d).num_columns()));
    }
  }
  return out;
}

// The exit code and the summary for the user: failures, then an interruption.
void summarise(RunOutcome& outcome, const Tally& tally, bool interrupted) {
  if (!tally.failed.empty()) {
    outcome.exit_code = 1;
    outcome.summary = fmt::format("{} node(s) failed:\n  {}", tally.failed.size(),
                                  fmt::join(tally.failed, "\n  "));
    if (!tally.skipped.empty())
      outcome.summary += fmt::format("\nnot run because of it: {}", fmt::join(tally.skipped, ", "));
  }
  if (interrupted) {
    outcome.exit_code = 130;
    outcome.summary +=
        (outcome.summary.empty() ? "" : "\n") +
        fmt::format(
            "interrupted: kept {} finished node(s); not finished: {}", tally.outputs.size(),
            tally.not_run.empty() ? "none" : fmt::format("{}", fmt::join(tally.not_run, ", ")));
  }
}

}  // namespace

RunOutcome execute(const Plan& plan, const RunOptions& opts, Progress& progress,
                   const std::atomic<bool>& cancel) {
  fs::create_directories(opts.out_dir);
  remove_stale_temporaries(opts.out_dir);
  RunOutcome outcome;
  h5::RunRecord record;
  record.start_time = iso_now();
  Execution ex(plan, opts, progress, cancel);
  if (!run_workers(ex, opts.jobs, progress)) {
    outcome.exit_code = 1;
    outcome.summary = "error: cannot start a worker thread (the system refused it)";
    return outcome;
  }
  // ---- results and provenance ----
  Tally tally;
  for (std::size_t v = 0; v < plan.nodes.size(); ++v) {
    NodeRun& r = ex.runs()[v];
    h5::NodeRecord rec =
        node_record(plan, v, r, ex.threads_of(v), node_ranks(plan.nodes[v], opts.mpi_workers));
    rec.status = settle(plan.nodes[v], r, tally);
    record.nodes.push_back(std::move(rec));
  }
  const bool interrupted = cancel.load();
  fill_run_record(record, plan, opts,
                  interrupted            ? "cancelled"
                  : tally.failed.empty() ? "ok"
                                         : "failed");
  outcome.produced = produced_lines(plan, tally);
  outcome.results = opts.out_dir / "results.h5";
  // The cache's writer thread finishes while HDF5 writes the outputs; what it could not store
  // is a warning of the node (after the node's other warnings).
  h5::write_results(outcome.results, tally.outputs, record, [&] {
    for (auto& [v, warning] : ex.finish_cache_writes())
      record.nodes[v].warnings.push_back(std::move(warning));
  });
  summarise(outcome, tally, interrupted);
  return outcome;
}

}  // namespace maic
