// The output cache: each node instance's outputs, keyed by what produced them.
#pragma once

#include <array>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "hdf5_store.hpp"
#include "maic/plugin.hpp"

namespace maic {

// hash(component name and version, resolved parameters, seed, thread count, input hashes, and
// the MPI rank count when above 1). The thread and rank counts are part of it because a parallel
// reduction may round differently with more threads or ranks; a rank count of 1 adds nothing, so
// the keys of every run on one process are those before ranks existed.
std::string cache_key(const Component& c, const Params& params, std::uint64_t seed, int threads,
                      const std::vector<std::pair<std::string, std::string>>& input_hashes,
                      int ranks = 1);

class Cache {
 public:
  // At most this many bytes of outputs wait for the writer (store_later); a faster producer
  // then waits for it. Queued outputs are held twice in memory, by the run and by the queue;
  // the default is large enough that a chain of small nodes never waits, so the writer's work
  // overlaps the run and the writing of results.h5.
  static constexpr std::size_t kMaxQueuedBytes = std::size_t{256} << 20;

  // An empty dir disables the cache.
  explicit Cache(std::filesystem::path dir, std::size_t max_queued_bytes = kMaxQueuedBytes)
      : dir_(std::move(dir)), max_queued_bytes_(max_queued_bytes) {}
  Cache(const Cache&) = delete;
  Cache& operator=(const Cache&) = delete;
  ~Cache();  // waits for the queued entries (drain)
  bool enabled() const { return !dir_.empty(); }
  // The stored outputs, or nothing (absent, unreadable or stale entries are misses). An entry
  // queued by store_later and not yet written is found too.
  std::optional<h5::DatumMap> load(const std::string& key) const;
  // Best effort: a cache that cannot be written costs a rerun, not the result. Returns the
  // reason it could not be written (a full disk, a permission), empty when it was.
  std::string store(const std::string& key, const h5::DatumMap& outputs) const;
  // Queues the entry for the cache's writer thread: the file system calls of a store (~0.1 ms
  // on ext4, docs/performance.md) leave the executor's critical path. Stores at once when no
  // thread can be started. A key already queued is not queued twice (same key, same outputs).
  void store_later(const std::string& key, h5::DatumMap outputs);
  // Waits until every queued entry is written; returns the keys that could not be, each with
  // the reason store() gave.
  std::vector<std::pair<std::string, std::string>> drain();
  std::filesystem::path entry_path(const std::string& key) const;

 private:
  void write_queued();  // the writer thread

  std::filesystem::path dir_;
  std::size_t max_queued_bytes_;
  // The writer thread's queue: keys in the order queued, their entries until written.
  mutable std::mutex mu_;
  std::condition_variable queued_, written_;
  std::deque<std::pair<std::string, std::size_t>> queue_;  // key, its outputs' size
  std::size_t queued_bytes_ = 0;
  std::map<std::string, h5::DatumMap> pending_;
  std::vector<std::pair<std::string, std::string>> failed_;
  bool stop_ = false;
  std::thread writer_;
  // The 256 folders <2 hex digits>/ this cache has made or found: each is checked once per run,
  // not on every store (a stat a node; docs/performance.md).
  mutable std::array<std::atomic<bool>, 256> made_{};
};

}  // namespace maic
