#include "executor.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <signal.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <ctime>
#include <map>
#include <mutex>
#include <thread>

#include "cache.hpp"
#include "hash.hpp"
#include "hdf5_store.hpp"
#include "join_sweep.hpp"

namespace fs = std::filesystem;

namespace maic {

namespace {

// The cache entry's slot for the warnings of the run that made it (not a port name: ports
// cannot start with '.').
const std::string kWarningsEntry = ".warnings";

enum class State { Waiting, Ready, Done, Failed, Skipped, Cancelled };

struct NodeRun {
  State state = State::Waiting;
  std::size_t next = 0, running = 0, finished = 0;
  bool announced = false, any_ran = false;
  std::vector<h5::DatumMap> parts;  // kept after the join when a consumer takes them one by one
  std::vector<std::map<std::string, std::string>> part_hashes;
  std::vector<std::string> keys;
  std::vector<std::uint64_t> seeds;
  std::vector<int> ranks;  // MPI rank that ran each instance (-1: reused from the cache)
  std::vector<std::pair<std::string, std::string>> input_hashes;
  std::map<std::string, const Datum*, std::less<>> inputs;
  h5::DatumMap outputs;
  std::map<std::string, std::string> output_hashes;
  std::string error;
  bool cancelled = false;
  std::vector<std::string> warnings;
  std::chrono::steady_clock::time_point start;
  double seconds = 0;
};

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

namespace {

// One instance about to run: what the scheduler decided under the lock.
struct Task {
  std::size_t node = 0, idx = 0;
  std::uint64_t seed = 0;
  std::map<std::string, const Datum*, std::less<>> inputs;
  std::string key, key_error, label;
};

// What running (or reusing) it gave.
struct TaskResult {
  h5::DatumMap outputs;
  std::string error;
  bool cancelled = false, reused = false;
  int ran_on = -1;  // MPI rank (0: here); -1: from the cache
  std::vector<std::string> warnings;
};

// A run of a plan: the nodes' states, the thread budget and the cache, shared by the worker
// threads under one mutex. Each step of a worker's loop is a method: pick the ready instance
// (pick), gather its inputs and cache key (start), run or reuse it without the lock
// (run_or_reuse), record it (finish_instance) and, after a node's last instance, join its
// instances and make its successors ready (finish_node).
class Execution {
 public:
  Execution(const Plan& plan, const RunOptions& opts, Progress& progress,
            const std::atomic<bool>& cancel)
      : plan_(plan),
        opts_(opts),
        progress_(progress),
        cancel_(cancel),
        n_(plan.nodes.size()),
        node_threads_(threads_per_node(plan, opts.jobs, opts.threads)),
        runs_(n_),
        keep_parts_(n_, 0),
        cache_(opts.use_cache ? (opts.cache_dir.empty() ? opts.out_dir / ".cache" : opts.cache_dir)
                              : fs::path()) {
    for (const auto& node : plan.nodes)
      for (const auto& in : node.inputs)
        if (in.stride) keep_parts_[in.source] = 1;
    for (std::size_t v = 0; v < n_; ++v)
      if (plan.preds[v].empty()) make_ready(v);
  }

  // The worker threads' loop, until nothing is ready or running.
  void worker();
  const std::vector<NodeRun>& runs() const { return runs_; }
  std::vector<NodeRun>& runs() { return runs_; }
  int threads_of(std::size_t v) const { return node_threads_[v]; }

 private:
  void make_ready(std::size_t v);
  void skip_descendants(std::size_t v);
  std::size_t pick() const;
  bool all_done() const;
  Task start(std::size_t v);
  TaskResult run_or_reuse(Task& task);
  void finish_instance(const Task& task, TaskResult& result, std::unique_lock<std::mutex>& lock);
  void finish_node(std::size_t v, std::unique_lock<std::mutex>& lock);

  const Plan& plan_;
  const RunOptions& opts_;
  Progress& progress_;
  const std::atomic<bool>& cancel_;
  const std::size_t n_;
  const std::vector<int> node_threads_;
  std::vector<NodeRun> runs_;
  std::vector<char> keep_parts_;  // a consumer takes the node's instances one by one
  Cache cache_;
  std::mutex mu_;
  std::condition_variable cv_;
  int tokens_ = 0;  // threads in use
};

// Called with the lock held when every predecessor of v is done.
void Execution::make_ready(std::size_t v) {
  NodeRun& r = runs_[v];
  for (const auto& in : plan_.nodes[v].inputs) {
    if (in.stride) continue;  // taken per instance, when the instance starts
    r.inputs[in.port] = &runs_[in.source].outputs.at(in.source_port);
    r.input_hashes.emplace_back(in.port, runs_[in.source].output_hashes.at(in.source_port));
  }
  std::sort(r.input_hashes.begin(), r.input_hashes.end());
  r.state = State::Ready;
}

void Execution::skip_descendants(std::size_t v) {
  std::vector<std::size_t> todo(plan_.succs[v].begin(), plan_.succs[v].end());
  while (!todo.empty()) {
    std::size_t s = todo.back();
    todo.pop_back();
    if (runs_[s].state != State::Waiting) continue;
    runs_[s].state = State::Skipped;
    runs_[s].error = fmt::format("skipped: depends on '{}'", plan_.nodes[v].name());
    progress_.node_finished(plan_.nodes[s].name(), "skipped", 0.0,
                            "(needs " + plan_.nodes[v].name() + ")");
    todo.insert(todo.end(), plan_.succs[s].begin(), plan_.succs[s].end());
  }
}

// The ready instance earliest in topological order goes first; when the thread budget cannot
// take it yet, wait rather than let later work overtake it (n_: nothing to start now).
std::size_t Execution::pick() const {
  if (cancel_.load()) return n_;
  for (std::size_t v : plan_.order) {
    const NodeRun& r = runs_[v];
    if (r.state != State::Ready || r.next >= plan_.nodes[v].instances.size()) continue;
    return tokens_ == 0 || tokens_ + node_threads_[v] <= opts_.threads ? v : n_;
  }
  return n_;
}

bool Execution::all_done() const {
  bool busy = false, more = false;
  for (const auto& r : runs_) busy |= r.running > 0;
  if (!cancel_.load())
    for (std::size_t v = 0; v < n_; ++v)
      more |= runs_[v].state == State::Ready && runs_[v].next < plan_.nodes[v].instances.size();
  return !busy && !more;
}

void Execution::worker() {
  std::unique_lock lock(mu_);
  for (;;) {
    const std::size_t v = pick();
    if (v == n_) {
      if (all_done()) {
        cv_.notify_all();
        return;
      }
      cv_.wait_for(lock, std::chrono::milliseconds(200));
      continue;
    }
    Task task = start(v);
    lock.unlock();
    TaskResult result = run_or_reuse(task);
    lock.lock();
    finish_instance(task, result, lock);
    cv_.notify_all();
  }
}

// Under the lock: takes node v's next instance, with its seed, inputs and cache key.
Task Execution::start(std::size_t v) {
  const PlanNode& node = plan_.nodes[v];
  NodeRun& r = runs_[v];
  Task t;
  t.node = v;
  t.idx = r.next++;
  // An instance that repeats an earlier one of the design (PlanNode::same_as) is not run: it
  // takes that one's outputs at the join.
  while (r.next < node.instances.size() && !node.same_as.empty() &&
         node.same_as[r.next] != r.next) {
    ++r.next;
    ++r.finished;
  }
  ++r.running;
  tokens_ += node_threads_[v];
  if (!r.announced) {
    r.announced = true;
    r.start = std::chrono::steady_clock::now();
    r.parts.resize(node.instances.size());
    r.keys.resize(node.instances.size());
    r.seeds.resize(node.instances.size());
    r.ranks.assign(node.instances.size(), -1);
    progress_.node_started(node.name(), node.decl.plugin, node.instances.size(), node_threads_[v]);
  }
  // a sampled `seed` replaces the index (sampling.hpp): equal draws, equal noise
  t.seed = node.instance_seed.empty()
               ? derive_seed(plan_.workflow.seed, node.name(), t.idx)
               : derive_seed(plan_.workflow.seed, node.name(),
                             static_cast<std::size_t>(node.instance_seed[t.idx]));
  t.inputs = r.inputs;
  std::vector<std::pair<std::string, std::string>> key_inputs = r.input_hashes;
  for (const auto& in : node.inputs) {
    if (!in.stride) continue;
    const NodeRun& src = runs_[in.source];
    t.inputs[in.port] = &src.parts[t.idx / in.stride].at(in.source_port);
    key_inputs.emplace_back(in.port, src.part_hashes[t.idx / in.stride].at(in.source_port));
  }
  std::sort(key_inputs.begin(), key_inputs.end());
  if (node.ref.component->cache_extra) {
    try {
      key_inputs.emplace_back(".extra", hash_text(node.ref.component->cache_extra(
                                            node.instances[t.idx], plan_.workflow.dir())));
    } catch (const std::exception& e) {
      t.key_error = e.what();
    }
  }
  t.key =
      cache_key(*node.ref.component, node.instances[t.idx], t.seed, node_threads_[v], key_inputs);
  t.label = node.swept() ? fmt::format("{}[{}]", node.name(), t.idx) : node.name();
  return t;
}

// Without the lock: the cache's entry, or a run here or on an MPI rank (then stored).
TaskResult Execution::run_or_reuse(Task& task) {
  const PlanNode& node = plan_.nodes[task.node];
  const int threads = node_threads_[task.node];
  TaskResult res;
  const bool cacheable = node.ref.component->cacheable && task.key_error.empty();
  if (auto hit = cacheable ? cache_.load(task.key) : std::nullopt) {
    res.outputs = std::move(*hit);
    res.reused = true;
    // The warnings of the run that made the entry travel with it.
    if (auto w = res.outputs.find(kWarningsEntry); w != res.outputs.end()) {
      res.warnings = std::get<Table>(w->second).str("warning");
      res.outputs.erase(w);
    }
    return res;
  }
  InstanceOutcome o;
  if (opts_.remote) {
    const std::string& label = task.label;
    RemoteResult rr = opts_.remote(RemoteTask{
        task.node, task.idx, task.seed, threads, label, std::move(task.inputs),
        [this, &label](double f, const std::string& m) { progress_.report(label, f, m); }});
    o.outputs.insert(rr.outputs.begin(), rr.outputs.end());
    o.warnings = std::move(rr.warnings);
    o.error = std::move(rr.error);
    res.ran_on = rr.rank;
  } else {
    InstanceContext ctx(*node.ref.component, node.instances[task.idx], std::move(task.inputs),
                        task.seed, threads, plan_.workflow.dir(), opts_.out_dir, task.label,
                        &progress_, &cancel_);
    o = run_instance(ctx);
    res.ran_on = 0;
  }
  res.warnings = std::move(o.warnings);
  res.cancelled = o.cancelled;
  res.error = std::move(o.error);
  if (!res.error.empty()) return res;
  res.outputs.insert(o.outputs.begin(), o.outputs.end());
  if (cacheable) {  // the warnings of the run travel with the entry
    h5::DatumMap entry = res.outputs;
    if (!res.warnings.empty()) entry[kWarningsEntry] = Table().add("warning", res.warnings);
    if (std::string why = cache_.store(task.key, entry); !why.empty()) {
      res.warnings.push_back("its outputs were not stored in the cache (" + why +
                             "); a rerun computes them again");
      progress_.warn(task.label, res.warnings.back());
    }
  }
  return res;
}

// Under the lock: records the instance; after the node's last one, fails it or joins it.
void Execution::finish_instance(const Task& task, TaskResult& result,
                                std::unique_lock<std::mutex>& lock) {
  const std::size_t v = task.node;
  const PlanNode& node = plan_.nodes[v];
  NodeRun& r = runs_[v];
  tokens_ -= node_threads_[v];
  --r.running;
  ++r.finished;
  r.any_ran |= !result.reused;
  r.keys[task.idx] = task.key;
  r.seeds[task.idx] = task.seed;
  r.ranks[task.idx] = result.ran_on;
  for (auto& w : result.warnings) r.warnings.push_back(node.swept() ? task.label + ": " + w : w);
  if (!result.error.empty()) {
    if (r.error.empty()) r.error = node.swept() ? task.label + ": " + result.error : result.error;
    r.cancelled |= result.cancelled;
    r.next = node.instances.size();  // start no more instances of a failed node
  } else {
    r.parts[task.idx] = std::move(result.outputs);
  }
  if (r.running != 0 || r.next < node.instances.size()) return;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
  if (!r.error.empty()) {
    r.state = r.cancelled ? State::Cancelled : State::Failed;
    progress_.node_finished(node.name(), r.cancelled ? "cancelled" : "failed", r.seconds, r.error);
    skip_descendants(v);
  } else if (r.finished == node.instances.size()) {
    finish_node(v, lock);
  }
}

// Called with the lock held, releases it while joining: node v's instances joined into its
// outputs (with their hashes for the cache keys downstream), then its successors made ready.
void Execution::finish_node(std::size_t v, std::unique_lock<std::mutex>& lock) {
  const PlanNode& node = plan_.nodes[v];
  NodeRun& r = runs_[v];
  lock.unlock();
  std::string join_error;
  h5::DatumMap joined;
  std::map<std::string, std::string> hashes;
  std::vector<std::map<std::string, std::string>> part_hashes;
  for (std::size_t i = 0; i < node.same_as.size(); ++i)
    if (const std::size_t j = node.same_as[i]; j != i) {
      r.parts[i] = r.parts[j];
      r.keys[i] = r.keys[j];
      r.seeds[i] = r.seeds[j];
      r.ranks[i] = r.ranks[j];
    }
  try {
    joined = join_sweep(node, r.parts);
    for (const auto& [port, d] : joined) hashes[port] = hash_datum(d);
    if (keep_parts_[v])
      for (const auto& part : r.parts) {
        auto& h = part_hashes.emplace_back();
        for (const auto& [port, d] : part) h[port] = hash_datum(d);
      }
  } catch (const std::exception& e) {
    join_error = e.what();
  }
  lock.lock();
  if (!join_error.empty()) {
    r.error = join_error;
    r.state = State::Failed;
    progress_.node_finished(node.name(), "failed", r.seconds, join_error);
    skip_descendants(v);
    return;
  }
  r.outputs = std::move(joined);
  r.output_hashes = std::move(hashes);
  r.part_hashes = std::move(part_hashes);
  if (!keep_parts_[v]) r.parts.clear();
  r.state = State::Done;
  progress_.node_finished(
      node.name(), r.any_ran ? "done" : "reused", r.seconds,
      r.warnings.empty() ? "" : fmt::format("{} warning(s)", r.warnings.size()));
  for (std::size_t s : plan_.succs[v]) {
    bool all = std::all_of(plan_.preds[s].begin(), plan_.preds[s].end(),
                           [&](std::size_t p) { return runs_[p].state == State::Done; });
    if (all && runs_[s].state == State::Waiting) make_ready(s);
  }
}

// The worker threads: fewer than asked when the system refuses threads (a memory cap); the
// results do not depend on how many workers there are, only on each instance's thread count.
// False when not even one could start.
bool run_workers(Execution& ex, int jobs, Progress& progress) {
  std::vector<std::thread> pool;
  for (int j = 0; j < std::max(1, jobs); ++j) {
    try {
      pool.emplace_back([&ex] { ex.worker(); });
    } catch (const std::system_error&) {
      if (pool.empty()) return false;
      progress.line(
          fmt::format("note: the system refused worker threads: {} node instances "
                      "at a time instead of {} (the results are the same)",
                      pool.size(), jobs));
      break;
    }
  }
  for (auto& t : pool) t.join();
  return true;
}

// A node's provenance: its component and library, parameters, sweep, seeds and cache keys.
h5::NodeRecord node_record(const Plan& plan, std::size_t v, const NodeRun& r, int threads) {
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
  rec.wall_seconds = r.seconds;
  rec.warnings = r.warnings;
  rec.error = r.error;
  for (std::size_t i = 0; i < r.keys.size(); ++i)
    if (!r.keys[i].empty()) {
      rec.seeds.push_back(r.seeds[i]);
      rec.cache_keys.push_back(r.keys[i]);
    }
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
    case State::Done:
      tally.outputs[node.name()] = std::move(r.outputs);
      return r.any_ran ? "ran" : "reused";
    case State::Failed:
      tally.failed.push_back(fmt::format("'{}' ({}): {}", node.name(), node.decl.plugin, r.error));
      return "failed";
    case State::Cancelled:
      tally.not_run.push_back(node.name());
      return "cancelled";
    case State::Skipped:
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
    h5::NodeRecord rec = node_record(plan, v, r, ex.threads_of(v));
    rec.status = settle(plan.nodes[v], r, tally);
    if (!opts.mpi_layout.empty()) rec.ranks = r.ranks;
    record.nodes.push_back(std::move(rec));
  }
  const bool interrupted = cancel.load();
  fill_run_record(record, plan, opts,
                  interrupted            ? "cancelled"
                  : tally.failed.empty() ? "ok"
                                         : "failed");
  outcome.produced = produced_lines(plan, tally);
  outcome.results = opts.out_dir / "results.h5";
  h5::write_results(outcome.results, tally.outputs, record);
  summarise(outcome, tally, interrupted);
  return outcome;
}

}  // namespace maic
