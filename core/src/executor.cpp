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

// A swept parameter's value repeated over a table's rows.
Column sweep_column(const std::string& name, const ParamSpec& spec, const Value& v,
                    std::size_t rows) {
  switch (sweep_column_type(spec)) {
    case ColumnType::Float64:
      return Column(name, spec.dimension.si_unit(), std::vector<double>(rows, v.as_real()));
    case ColumnType::Int64:
      return Column(name, "1",
                    std::vector<std::int64_t>(
                        rows, v.kind() == Value::Kind::Bool ? v.as_bool() : v.as_int()));
    default:
      return Column(name, "1",
                    std::vector<std::string>(rows, v.is_string() ? v.as_string() : v.canonical()));
  }
}

// Joins the instances of a swept node into one table per port, adding the swept parameters.
h5::DatumMap join_sweep(const PlanNode& node, const std::vector<h5::DatumMap>& parts) {
  if (!node.swept()) return parts.front();
  const Component& c = *node.ref.component;
  h5::DatumMap out;
  for (const auto& port : c.outputs) {
    std::vector<Table> tables;
    for (std::size_t i = 0; i < parts.size(); ++i) {
      const Datum& d = parts[i].at(port.name);
      Table t;
      if (const auto* s = std::get_if<Scalar>(&d)) {
        t.add(port.name, s->unit, std::vector<double>{s->value});
      } else {
        t = std::get<Table>(d);
      }
      tables.push_back(std::move(t));
    }
    for (std::size_t a = 0; a < node.sweep_names.size(); ++a) {
      const std::string& name = node.sweep_names[a];
      const ParamSpec& spec = *node.sweep_specs[a];
      // A component that already reports the swept value in a column of that name (every row
      // equal to the swept value) needs no second copy; any other column of that name keeps
      // its meaning and the swept value goes in "sweep.<name>".
      bool echoed = true;
      for (std::size_t i = 0; i < tables.size() && echoed; ++i) {
        const Column* col = tables[i].find(name);
        const Column expected = sweep_column(name, spec, node.sweep_point[i][a], tables[i].rows());
        echoed = col && col->type() == expected.type() && col->data() == expected.data();
      }
      const bool clash = !echoed && tables.front().has(name);
      for (std::size_t i = 0; i < tables.size(); ++i) {
        if (echoed) continue;
        Column col = sweep_column(name, spec, node.sweep_point[i][a], tables[i].rows());
        tables[i].add(Column(clash ? "sweep." + name : name, col.unit(), col.data()));
      }
    }
    out[port.name] = concatenate(tables);
  }
  return out;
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

RunOutcome execute(const Plan& plan, const RunOptions& opts, Progress& progress,
                   const std::atomic<bool>& cancel) {
  const std::size_t n = plan.nodes.size();
  const std::vector<int> node_threads = threads_per_node(plan, opts.jobs, opts.threads);
  std::vector<NodeRun> runs(n);
  std::vector<std::size_t> rank(n);  // position in topological order: the scheduling priority
  for (std::size_t i = 0; i < plan.order.size(); ++i) rank[plan.order[i]] = i;
  std::vector<char> keep_parts(n, 0);
  for (const auto& node : plan.nodes)
    for (const auto& in : node.inputs)
      if (in.stride) keep_parts[in.source] = 1;

  fs::create_directories(opts.out_dir);
  remove_stale_temporaries(opts.out_dir);
  Cache cache(opts.use_cache ? (opts.cache_dir.empty() ? opts.out_dir / ".cache" : opts.cache_dir)
                             : fs::path());
  RunOutcome outcome;
  h5::RunRecord record;
  record.start_time = iso_now();

  std::mutex mu;
  std::condition_variable cv;
  int tokens = 0;  // threads in use

  // Called with the lock held when every predecessor of v is done.
  auto make_ready = [&](std::size_t v) {
    NodeRun& r = runs[v];
    const PlanNode& node = plan.nodes[v];
    for (const auto& in : node.inputs) {
      if (in.stride) continue;  // taken per instance, when the instance starts
      const Datum& d = runs[in.source].outputs.at(in.source_port);
      r.inputs[in.port] = &d;
      r.input_hashes.emplace_back(in.port, runs[in.source].output_hashes.at(in.source_port));
    }
    std::sort(r.input_hashes.begin(), r.input_hashes.end());
    r.state = State::Ready;
  };
  auto skip_descendants = [&](std::size_t v) {
    std::vector<std::size_t> todo(plan.succs[v].begin(), plan.succs[v].end());
    while (!todo.empty()) {
      std::size_t s = todo.back();
      todo.pop_back();
      if (runs[s].state != State::Waiting) continue;
      runs[s].state = State::Skipped;
      runs[s].error = fmt::format("skipped: depends on '{}'", plan.nodes[v].name());
      progress.node_finished(plan.nodes[s].name(), "skipped", 0.0,
                             "(needs " + plan.nodes[v].name() + ")");
      todo.insert(todo.end(), plan.succs[s].begin(), plan.succs[s].end());
    }
  };
  for (std::size_t v = 0; v < n; ++v)
    if (plan.preds[v].empty()) make_ready(v);

  auto worker = [&]() {
    std::unique_lock lock(mu);
    for (;;) {
      // The ready instance earliest in topological order goes first; when the thread budget
      // cannot take it yet, wait rather than let later work overtake it.
      std::size_t pick = n;
      if (!cancel.load()) {
        for (std::size_t v : plan.order) {
          NodeRun& r = runs[v];
          if (r.state != State::Ready || r.next >= plan.nodes[v].instances.size()) continue;
          if (tokens == 0 || tokens + node_threads[v] <= opts.threads) pick = v;
          break;
        }
      }
      if (pick == n) {
        bool busy = false;
        for (const auto& r : runs) busy |= r.running > 0;
        bool more = false;
        if (!cancel.load())
          for (std::size_t v = 0; v < n; ++v)
            more |= runs[v].state == State::Ready && runs[v].next < plan.nodes[v].instances.size();
        if (!busy && !more) {
          cv.notify_all();
          return;
        }
        cv.wait_for(lock, std::chrono::milliseconds(200));
        continue;
      }
      const PlanNode& node = plan.nodes[pick];
      NodeRun& r = runs[pick];
      const std::size_t idx = r.next++;
      // An instance that repeats an earlier one of the design (PlanNode::same_as) is not run:
      // it takes that one's outputs at the join.
      while (r.next < node.instances.size() && !node.same_as.empty() &&
             node.same_as[r.next] != r.next) {
        ++r.next;
        ++r.finished;
      }
      ++r.running;
      tokens += node_threads[pick];
      if (!r.announced) {
        r.announced = true;
        r.start = std::chrono::steady_clock::now();
        r.parts.resize(node.instances.size());
        r.keys.resize(node.instances.size());
        r.seeds.resize(node.instances.size());
        r.ranks.assign(node.instances.size(), -1);
        progress.node_started(node.name(), node.decl.plugin, node.instances.size(),
                              node_threads[pick]);
      }
      // a sampled `seed` replaces the index (sampling.hpp): equal draws, equal noise
      const std::uint64_t seed =
          node.instance_seed.empty()
              ? derive_seed(plan.workflow.seed, node.name(), idx)
              : derive_seed(plan.workflow.seed, node.name(),
                            static_cast<std::size_t>(node.instance_seed[idx]));
      auto inputs = r.inputs;
      std::vector<std::pair<std::string, std::string>> key_inputs = r.input_hashes;
      for (const auto& in : node.inputs) {
        if (!in.stride) continue;
        const NodeRun& src = runs[in.source];
        inputs[in.port] = &src.parts[idx / in.stride].at(in.source_port);
        key_inputs.emplace_back(in.port, src.part_hashes[idx / in.stride].at(in.source_port));
      }
      std::sort(key_inputs.begin(), key_inputs.end());
      std::string key_error;
      if (node.ref.component->cache_extra) {
        try {
          key_inputs.emplace_back(".extra", hash_text(node.ref.component->cache_extra(
                                                node.instances[idx], plan.workflow.dir())));
        } catch (const std::exception& e) {
          key_error = e.what();
        }
      }
      const std::string key =
          cache_key(*node.ref.component, node.instances[idx], seed, node_threads[pick], key_inputs);
      const std::string label =
          node.swept() ? fmt::format("{}[{}]", node.name(), idx) : node.name();
      lock.unlock();

      h5::DatumMap outputs;
      std::string error;
      bool was_cancelled = false, reused = false;
      int ran_on = -1;
      std::vector<std::string> warnings;
      const bool cacheable = node.ref.component->cacheable && key_error.empty();
      if (auto hit = cacheable ? cache.load(key) : std::nullopt) {
        outputs = std::move(*hit);
        reused = true;
        // The warnings of the run that made the entry travel with it.
        if (auto w = outputs.find(kWarningsEntry); w != outputs.end()) {
          warnings = std::get<Table>(w->second).str("warning");
          outputs.erase(w);
        }
      } else {
        // here, or on an MPI worker rank
        InstanceOutcome o;
        if (opts.remote) {
          RemoteResult rr =
              opts.remote(RemoteTask{pick, idx, seed, node_threads[pick], label, std::move(inputs),
                                     [&progress, &label](double f, const std::string& m) {
                                       progress.report(label, f, m);
                                     }});
          o.outputs.insert(rr.outputs.begin(), rr.outputs.end());
          o.warnings = std::move(rr.warnings);
          o.error = std::move(rr.error);
          ran_on = rr.rank;
        } else {
          InstanceContext ctx(*node.ref.component, node.instances[idx], std::move(inputs), seed,
                              node_threads[pick], plan.workflow.dir(), opts.out_dir, label,
                              &progress, &cancel);
          o = run_instance(ctx);
          ran_on = 0;
        }
        warnings = std::move(o.warnings);
        was_cancelled = o.cancelled;
        error = std::move(o.error);
        if (error.empty()) {
          outputs.insert(o.outputs.begin(), o.outputs.end());
          if (cacheable) {  // the warnings of the run travel with the entry
            h5::DatumMap entry = outputs;
            if (!warnings.empty()) entry[kWarningsEntry] = Table().add("warning", warnings);
            if (std::string why = cache.store(key, entry); !why.empty()) {
              warnings.push_back("its outputs were not stored in the cache (" + why +
                                 "); a rerun computes them again");
              progress.warn(label, warnings.back());
            }
          }
        }
      }

      lock.lock();
      tokens -= node_threads[pick];
      --r.running;
      ++r.finished;
      r.any_ran |= !reused;
      r.keys[idx] = key;
      r.seeds[idx] = seed;
      r.ranks[idx] = ran_on;
      for (auto& w : warnings) r.warnings.push_back(node.swept() ? label + ": " + w : w);
      if (!error.empty()) {
        if (r.error.empty()) r.error = node.swept() ? label + ": " + error : error;
        r.cancelled |= was_cancelled;
        r.next = node.instances.size();  // start no more instances of a failed node
      } else {
        r.parts[idx] = std::move(outputs);
      }
      const bool last = r.running == 0 && r.next >= node.instances.size();
      if (last) {
        r.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count();
        if (!r.error.empty()) {
          r.state = r.cancelled ? State::Cancelled : State::Failed;
          progress.node_finished(node.name(), r.cancelled ? "cancelled" : "failed", r.seconds,
                                 r.error);
          skip_descendants(pick);
        } else if (r.finished == node.instances.size()) {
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
            if (keep_parts[pick])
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
            progress.node_finished(node.name(), "failed", r.seconds, join_error);
            skip_descendants(pick);
          } else {
            r.outputs = std::move(joined);
            r.output_hashes = std::move(hashes);
            r.part_hashes = std::move(part_hashes);
            if (!keep_parts[pick]) r.parts.clear();
            r.state = State::Done;
            progress.node_finished(
                node.name(), r.any_ran ? "done" : "reused", r.seconds,
                r.warnings.empty() ? "" : fmt::format("{} warning(s)", r.warnings.size()));
            for (std::size_t s : plan.succs[pick]) {
              bool all = std::all_of(plan.preds[s].begin(), plan.preds[s].end(),
                                     [&](std::size_t p) { return runs[p].state == State::Done; });
              if (all && runs[s].state == State::Waiting) make_ready(s);
            }
          }
        }
      }
      cv.notify_all();
    }
  };

  std::vector<std::thread> pool;
  // Fewer workers than asked when the system refuses threads (a memory cap): the results do not
  // depend on how many workers there are, only on each instance's thread count.
  for (int j = 0; j < std::max(1, opts.jobs); ++j) {
    try {
      pool.emplace_back(worker);
    } catch (const std::system_error&) {
      if (pool.empty()) {
        outcome.exit_code = 1;
        outcome.summary = "error: cannot start a worker thread (the system refused it)";
        return outcome;
      }
      progress.line(
          fmt::format("note: the system refused worker threads: {} node instances "
                      "at a time instead of {} (the results are the same)",
                      pool.size(), opts.jobs));
      break;
    }
  }
  for (auto& t : pool) t.join();

  // ---- results and provenance ----
  std::map<std::string, h5::DatumMap> outputs;
  std::vector<std::string> failed, skipped, not_run;
  for (std::size_t v = 0; v < n; ++v) {
    const PlanNode& node = plan.nodes[v];
    NodeRun& r = runs[v];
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
    rec.threads = node_threads[v];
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
    switch (r.state) {
      case State::Done:
        rec.status = r.any_ran ? "ran" : "reused";
        outputs[node.name()] = std::move(r.outputs);
        break;
      case State::Failed:
        rec.status = "failed";
        failed.push_back(fmt::format("'{}' ({}): {}", node.name(), node.decl.plugin, r.error));
        break;
      case State::Cancelled:
        rec.status = "cancelled";
        not_run.push_back(node.name());
        break;
      case State::Skipped:
        rec.status = "skipped";
        skipped.push_back(node.name());
        not_run.push_back(node.name());
        break;
      default:
        rec.status = "not run";
        not_run.push_back(node.name());
        break;
    }
    if (!opts.mpi_layout.empty()) rec.ranks = r.ranks;
    record.nodes.push_back(std::move(rec));
  }
  const bool interrupted = cancel.load();
  record.status = interrupted ? "cancelled" : failed.empty() ? "ok" : "failed";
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
  const bool sinks_only = plan.nodes.size() > 20;
  for (std::size_t v : plan.order) {
    auto it = outputs.find(plan.nodes[v].name());
    if (it == outputs.end() || (sinks_only && !plan.succs[v].empty())) continue;
    for (const auto& [port, d] : it->second) {
      if (const auto* s = std::get_if<Scalar>(&d))
        outcome.produced.push_back(fmt::format("{}.{} = {:.6g}{}", it->first, port, s->value,
                                               s->unit == "1" ? "" : " " + s->unit));
      else
        outcome.produced.push_back(fmt::format("{}.{}: table, {} rows x {} columns", it->first,
                                               port, std::get<Table>(d).rows(),
                                               std::get<Table>(d).num_columns()));
    }
  }
  outcome.results = opts.out_dir / "results.h5";
  h5::write_results(outcome.results, outputs, record);

  if (!failed.empty()) {
    outcome.exit_code = 1;
    outcome.summary =
        fmt::format("{} node(s) failed:\n  {}", failed.size(), fmt::join(failed, "\n  "));
    if (!skipped.empty())
      outcome.summary += fmt::format("\nnot run because of it: {}", fmt::join(skipped, ", "));
  }
  if (interrupted) {
    outcome.exit_code = 130;
    outcome.summary +=
        (outcome.summary.empty() ? "" : "\n") +
        fmt::format("interrupted: kept {} finished node(s); not finished: {}", outputs.size(),
                    not_run.empty() ? "none" : fmt::format("{}", fmt::join(not_run, ", ")));
  }
  return outcome;
}

}  // namespace maic
