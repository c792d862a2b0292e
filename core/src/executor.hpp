// Runs a checked plan: node instances in dependency order, concurrently up to --jobs, with the
// cache, progress lines, failure isolation and Ctrl-C; then writes results.h5.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "hdf5_store.hpp"

#include "progress.hpp"
#include "resolve.hpp"

namespace maic {

// One node instance handed to another process (an MPI rank, mpi_pool.hpp) instead of running
// here; the inputs are this process's, valid until the call returns.
struct RemoteTask {
  std::size_t node = 0;      // index into Plan::nodes
  std::size_t instance = 0;  // index into its instances
  std::uint64_t seed = 0;
  int threads = 1;
  // An MPI-parallel component's instance (Component::mpi_parallel) runs on this many workers
  // at once; 1 for the others
  int ranks = 1;
  std::string label;  // "node" or "node[3]"
  std::map<std::string, const Datum*, std::less<>> inputs;
  std::function<void(double, const std::string&)> on_progress;  // the instance's reports
};
struct RemoteResult {
  h5::DatumMap outputs;
  std::vector<std::string> warnings;
  std::string error;  // non-empty: the instance failed (or was lost with its process)
  int rank = 0;       // who ran it
};

struct RunOptions {
  std::filesystem::path out_dir;
  std::filesystem::path cache_dir;  // empty: out_dir/.cache
  bool use_cache = true;
  int jobs = 1;     // concurrent node instances
  int threads = 1;  // cores shared among them
  std::string command_line;
  // Set under MPI: runs an instance on another rank and waits for its outputs. The executor
  // keeps scheduling, caching and writing here.
  std::function<RemoteResult(const RemoteTask&)> remote;
  std::string mpi_layout;  // for the provenance, e.g. "3 ranks: rank 0 schedules, 2 workers"
  int mpi_workers = 0;     // the ranks that run instances under mpirun; 0 without
  // Without a pool but with MPI started (`mpirun -np 1`): the communicator an MPI-parallel
  // component runs on here (MPI_COMM_SELF's Fortran handle); kNoCommunicator without MPI.
  int local_comm = RunContext::kNoCommunicator;
};

struct RunOutcome {
  int exit_code = 0;  // 0 ok, 1 a node failed, 130 interrupted
  std::filesystem::path results;
  std::string summary;  // for the user, when something went wrong
  // One line per output of the final nodes (every node when the workflow is small): scalars with
  // their value and unit, tables by shape.
  std::vector<std::string> produced;
};

// Threads each instance of a node may use: the cores divided among the instances that can run
// at the same time as it (those at the same depth of the DAG, at most `jobs`). Deterministic for
// a given workflow, jobs and threads, so that results are too.
std::vector<int> threads_per_node(const Plan& plan, int jobs, int threads);

// The ranks each instance of a node runs on: 1, or for an MPI-parallel component its `ranks:`,
// by default every worker (1 without mpirun). Part of its cache key when above 1: a domain
// decomposition's sums depend on the rank count.
int node_ranks(const PlanNode& node, int mpi_workers);

// Empty when every node's `ranks:` fits the run (mpi_workers as RunOptions); else why not,
// naming the file, line and node.
std::string ranks_problem(const Plan& plan, int mpi_workers);

RunOutcome execute(const Plan& plan, const RunOptions& opts, Progress& progress,
                   const std::atomic<bool>& cancel);

}  // namespace maic
