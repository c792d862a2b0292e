// The scheduler of `maic run` (executor.hpp): a run of a plan, node instances in dependency
// order on worker threads, each looked up in the cache or run here or on an MPI rank, a node's
// instances joined when its last one is done. execute() (executor.cpp) starts it and writes
// what it leaves in the nodes' runs into results.h5.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "cache.hpp"
#include "executor.hpp"

namespace maic {

enum class NodeState { Waiting, Ready, Done, Failed, Skipped, Cancelled };

// What became of one node of the plan, and what its consumers and the provenance need from it.
struct NodeRun {
  NodeState state = NodeState::Waiting;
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
  // Each instance's warnings: listed in instance order (warnings()), so that -j > 1 lists them
  // as -j 1 does, whatever order the instances finished in.
  std::vector<std::vector<std::string>> instance_warnings;
  std::vector<std::string> warnings() const {
    std::vector<std::string> all;
    for (const auto& ws : instance_warnings) all.insert(all.end(), ws.begin(), ws.end());
    return all;
  }
  std::chrono::steady_clock::time_point start;
  double seconds = 0;
};

// A run of a plan: the nodes' states, the thread budget and the cache, shared by the worker
// threads under one mutex. Each step of a worker's loop is a method: pick the ready instance
// (pick), gather its inputs and cache key (start), run or reuse it without the lock
// (run_or_reuse), record it (finish_instance) and, after a node's last instance, join its
// instances and make its successors ready (finish_node).
class Execution {
 public:
  Execution(const Plan& plan, const RunOptions& opts, Progress& progress,
            const std::atomic<bool>& cancel);

  // The worker threads' loop, until nothing is ready or running.
  void worker();
  const std::vector<NodeRun>& runs() const { return runs_; }
  std::vector<NodeRun>& runs() { return runs_; }
  int threads_of(std::size_t v) const { return node_threads_[v]; }
  // After the workers: waits for the cache's writer; the entries it could not store, each as
  // (node, warning), in node and instance order.
  std::vector<std::pair<std::size_t, std::string>> finish_cache_writes();

 private:
  struct Task;        // one instance about to run
  struct TaskResult;  // what running or reusing it gave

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
  // Queued cache entries: key -> the node, instance and label that made it (the first of them).
  std::map<std::string, std::tuple<std::size_t, std::size_t, std::string>> queued_;
  std::mutex mu_;
  std::condition_variable cv_;
  int tokens_ = 0;  // threads in use
};

// The worker threads: fewer than asked when the system refuses threads (a memory cap); the
// results do not depend on how many workers there are, only on each instance's thread count.
// False when not even one could start.
bool run_workers(Execution& ex, int jobs, Progress& progress);

}  // namespace maic
