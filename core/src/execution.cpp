#include "execution.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <thread>

#include "hash.hpp"
#include "join_sweep.hpp"

namespace fs = std::filesystem;

namespace maic {

namespace {

// The cache entry's slot for the warnings of the run that made it (not a port name: ports
// cannot start with '.').
const std::string kWarningsEntry = ".warnings";

}  // namespace

// One instance about to run: what the scheduler decided under the lock.
struct Execution::Task {
  std::size_t node = 0, idx = 0;
  std::uint64_t seed = 0;
  std::map<std::string, const Datum*, std::less<>> inputs;
  std::string key, key_error, label;
};

// What running (or reusing) it gave.
struct Execution::TaskResult {
  h5::DatumMap outputs;
  std::string error;
  bool cancelled = false, reused = false;
  bool queued = false;  // its outputs wait for the cache's writer
  int ran_on = -1;      // MPI rank (0: here); -1: from the cache
  std::vector<std::string> warnings;
};

Execution::Execution(const Plan& plan, const RunOptions& opts, Progress& progress,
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

// Called with the lock held when every predecessor of v is done.
void Execution::make_ready(std::size_t v) {
  NodeRun& r = runs_[v];
  for (const auto& in : plan_.nodes[v].inputs) {
    if (in.stride) continue;  // taken per instance, when the instance starts
    r.inputs[in.port] = &runs_[in.source].outputs.at(in.source_port);
    r.input_hashes.emplace_back(in.port, runs_[in.source].output_hashes.at(in.source_port));
  }
  std::sort(r.input_hashes.begin(), r.input_hashes.end());
  r.state = NodeState::Ready;
}

void Execution::skip_descendants(std::size_t v) {
  std::vector<std::size_t> todo(plan_.succs[v].begin(), plan_.succs[v].end());
  while (!todo.empty()) {
    std::size_t s = todo.back();
    todo.pop_back();
    if (runs_[s].state != NodeState::Waiting) continue;
    runs_[s].state = NodeState::Skipped;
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
    if (r.state != NodeState::Ready || r.next >= plan_.nodes[v].instances.size()) continue;
    return tokens_ == 0 || tokens_ + node_threads_[v] <= opts_.threads ? v : n_;
  }
  return n_;
}

bool Execution::all_done() const {
  bool busy = false, more = false;
  for (const auto& r : runs_) busy |= r.running > 0;
  if (!cancel_.load())
    for (std::size_t v = 0; v < n_; ++v)
      more |= runs_[v].state == NodeState::Ready && runs_[v].next < plan_.nodes[v].instances.size();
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
Execution::Task Execution::start(std::size_t v) {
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
  t.key = cache_key(*node.ref.component, node.instances[t.idx], t.seed, node_threads_[v],
                    key_inputs, node_ranks(node, opts_.mpi_workers));
  t.label = node.swept() ? fmt::format("{}[{}]", node.name(), t.idx) : node.name();
  return t;
}

// Without the lock: the cache's entry, or a run here or on an MPI rank (then stored).
Execution::TaskResult Execution::run_or_reuse(Task& task) {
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
        task.node, task.idx, task.seed, threads, node_ranks(node, opts_.mpi_workers), label,
        std::move(task.inputs),
        [this, &label](double f, const std::string& m) { progress_.report(label, f, m); }});
    o.outputs.insert(rr.outputs.begin(), rr.outputs.end());
    o.warnings = std::move(rr.warnings);
    o.error = std::move(rr.error);
    res.ran_on = rr.rank;
  } else {
    InstanceContext ctx(*node.ref.component, node.instances[task.idx], std::move(task.inputs),
                        task.seed, threads, plan_.workflow.dir(), opts_.out_dir, task.label,
                        &progress_, &cancel_);
    if (node.ref.component->mpi_parallel) ctx.set_communicator(opts_.local_comm);
    o = run_instance(ctx);
    res.ran_on = 0;
  }
  res.warnings = std::move(o.warnings);
  res.cancelled = o.cancelled;
  res.error = std::move(o.error);
  if (!res.error.empty()) return res;
  res.outputs.insert(o.outputs.begin(), o.outputs.end());
  if (cacheable && cache_.enabled()) {  // the warnings of the run travel with the entry
    h5::DatumMap entry = res.outputs;
    if (!res.warnings.empty()) entry[kWarningsEntry] = Table().add("warning", res.warnings);
    cache_.store_later(task.key, std::move(entry));
    res.queued = true;
  }
  return res;
}

// The entries the cache's writer could not store, as warnings of the nodes whose instances made
// them, in node and instance order (the writer's order depends on the workers').
std::vector<std::pair<std::size_t, std::string>> Execution::finish_cache_writes() {
  std::vector<std::tuple<std::size_t, std::size_t, std::string>> found;
  for (const auto& [key, why] : cache_.drain()) {
    const auto it = queued_.find(key);
    if (it == queued_.end()) continue;
    const auto& [v, idx, label] = it->second;
    const std::string w =
        "its outputs were not stored in the cache (" + why + "); a rerun computes them again";
    progress_.warn(label, w);
    found.emplace_back(v, idx, plan_.nodes[v].swept() ? label + ": " + w : w);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::pair<std::size_t, std::string>> out;
  for (auto& [v, idx, w] : found) out.emplace_back(v, std::move(w));
  return out;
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
  if (r.instance_warnings.size() < node.instances.size())
    r.instance_warnings.resize(node.instances.size());
  for (auto& w : result.warnings)
    r.instance_warnings[task.idx].push_back(node.swept() ? task.label + ": " + w : w);
  if (result.queued) queued_.try_emplace(task.key, v, task.idx, task.label);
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
    r.state = r.cancelled ? NodeState::Cancelled : NodeState::Failed;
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
    r.state = NodeState::Failed;
    progress_.node_finished(node.name(), "failed", r.seconds, join_error);
    skip_descendants(v);
    return;
  }
  r.outputs = std::move(joined);
  r.output_hashes = std::move(hashes);
  r.part_hashes = std::move(part_hashes);
  if (!keep_parts_[v]) r.parts.clear();
  r.state = NodeState::Done;
  progress_.node_finished(
      node.name(), r.any_ran ? "done" : "reused", r.seconds,
      r.warnings().empty() ? "" : fmt::format("{} warning(s)", r.warnings().size()));
  for (std::size_t s : plan_.succs[v]) {
    bool all = std::all_of(plan_.preds[s].begin(), plan_.preds[s].end(),
                           [&](std::size_t p) { return runs_[p].state == NodeState::Done; });
    if (all && runs_[s].state == NodeState::Waiting) make_ready(s);
  }
}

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

}  // namespace maic
