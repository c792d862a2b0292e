// `mpirun -np N maic run ...`: rank 0 schedules the workflow (executor, cache, results.h5) and
// hands each node instance that is not in the cache to an idle worker rank; the workers load
// the same workflow and plugins, run the instances they are sent and send the outputs back as
// bytes (datum_bytes.hpp). No file system is shared for results: only rank 0 writes. Workers
// read the workflow and its data files at the same paths as rank 0. Built with MAIC_WITH_MPI.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <vector>

#include "executor.hpp"
#include "resolve.hpp"

namespace maic::mpi {

// MPI_Init when this process was started by mpirun (its environment says so), else nothing;
// MPI_Finalize on destruction.
class Session {
 public:
  Session(int& argc, char**& argv);
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  bool active() const { return size_ > 1; }
  bool initialised() const { return initialised_; }

 private:
  bool initialised_ = false;
  int rank_ = 0, size_ = 1;
};

// MPI_COMM_SELF as a Fortran handle (RunContext::mpi_communicator).
int self_communicator();

// Rank 0's side: run() sends an instance to an idle worker and waits for its result (callable
// from every executor thread: MPI calls are serialised here). An MPI-parallel component's
// instance goes to task.ranks idle workers at once, which form a communicator for it; the
// requests are served first come, first served, so a group waiting for its ranks is not starved
// by single instances taking each rank as it frees. The destructor stops the workers.
class Pool {
 public:
  explicit Pool(int size);
  ~Pool();
  RemoteResult run(const Plan& plan, const RemoteTask& task);

 private:
  std::vector<int> take(int k);  // the k lowest idle ranks, once this request's turn comes
  void give_back(const std::vector<int>& ranks);
  std::string poll_replies(const std::vector<int>& group, const RemoteTask& task);

  std::mutex mpi_;  // one MPI call at a time (MPI_THREAD_SERIALIZED)
  std::mutex idle_mu_;
  std::condition_variable idle_cv_;
  std::vector<int> idle_;              // descending
  std::deque<std::uint64_t> waiting_;  // the requests' tickets, in arrival order
  std::uint64_t next_ticket_ = 0;
  int size_;
};

// A worker rank: runs what rank 0 sends until told to stop. Returns the process exit code.
int worker_loop(const Plan& plan, const std::filesystem::path& out_dir,
                const std::atomic<bool>& cancel);

}  // namespace maic::mpi
