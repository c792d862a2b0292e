#include "cache.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <functional>
#include <iterator>
#include <system_error>
#include <thread>
#include <type_traits>
#include <variant>

#include "datum_bytes.hpp"
#include "hash.hpp"

namespace fs = std::filesystem;

namespace maic {

std::string cache_key(const Component& c, const Params& params, std::uint64_t seed, int threads,
                      const std::vector<std::pair<std::string, std::string>>& input_hashes,
                      int ranks) {
  Hasher h;
  h.text("maic-cache-v1").text(c.name).text(c.version).text(params.canonical()).u64(seed);
  h.u64(static_cast<std::uint64_t>(threads));
  h.u64(input_hashes.size());
  for (const auto& [port, hash] : input_hashes) h.text(port).text(hash);
  if (ranks > 1) h.text("ranks").u64(static_cast<std::uint64_t>(ranks));
  return h.hex();
}

// An entry is one file: a header line, the key, the XXH3-128 of the payload (hex, one line
// each), then the payload (datum_bytes.hpp). The checksum makes a damaged entry a miss instead
// of data: a flipped byte anywhere changes it (issue 16). Written to a temporary name and
// renamed, so a crash leaves the old entry or none, never half of one.
constexpr std::string_view kEntryMagic = "maic-cache-entry 2\n";

fs::path Cache::entry_path(const std::string& key) const {
  return dir_ / key.substr(0, 2) / (key + ".bin");
}

std::optional<h5::DatumMap> Cache::load(const std::string& key) const {
  if (!enabled()) return std::nullopt;
  {
    std::lock_guard lock(mu_);
    if (auto it = pending_.find(key); it != pending_.end()) return it->second;
  }
  fs::path p = entry_path(key);
  // Entries of maic before the binary format (HDF5, no checksum) are misses: damaged, they
  // could crash HDF5, and recomputing them is safe. A missing entry fails the open (no stat
  // first: one system call less a node).
  std::ifstream in(p, std::ios::binary);
  if (!in.is_open()) return std::nullopt;
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::size_t head = kEntryMagic.size() + 2 * 33;  // magic, key and checksum lines
  if (!in.good() && !in.eof()) return std::nullopt;
  if (data.size() < head || data.compare(0, kEntryMagic.size(), kEntryMagic) != 0 ||
      data.compare(kEntryMagic.size(), 32, key) != 0)
    return std::nullopt;
  const std::string payload = data.substr(head);
  if (data.compare(kEntryMagic.size() + 33, 32, hash_text(payload)) != 0) return std::nullopt;
  try {
    bytes::Reader r(payload);
    return r.datums();
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

std::string Cache::store(const std::string& key, const h5::DatumMap& outputs) const {
  if (!enabled()) return "the cache is off";
  try {
    const fs::path p = entry_path(key);
    std::atomic<bool>& made = made_[std::stoul(key.substr(0, 2), nullptr, 16) & 0xff];
    if (!made.load(std::memory_order_relaxed)) {
      fs::create_directories(p.parent_path());
      made.store(true, std::memory_order_relaxed);
    }
    bytes::Writer w;
    w.datums(outputs);
    const std::string checksum = hash_text(w.data());
    // A name of this process and thread: two writers of one key never share a temporary.
    const fs::path tmp =
        p.string() + fmt::format(".tmp-{}-{}", static_cast<long>(getpid()),
                                 std::hash<std::thread::id>{}(std::this_thread::get_id()));
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      out << kEntryMagic << key << '\n' << checksum << '\n' << w.data();
      out.close();
      if (!out) {
        const int err = errno;  // what the failed write or close left
        std::error_code ec;
        fs::remove(tmp, ec);
        return fmt::format("cannot write '{}': {}", tmp.string(),
                           err ? std::strerror(err) : "write failed");
      }
    }
    fs::rename(tmp, p);
    return {};
  } catch (const std::exception& e) {
    return e.what();
  }
}

// The memory a queued entry holds, roughly (what the queue bound counts).
std::size_t approx_bytes(const h5::DatumMap& outputs) {
  std::size_t n = 0;
  for (const auto& [port, d] : outputs) {
    n += 64 + port.size();
    if (const auto* t = std::get_if<Table>(&d))
      for (const auto& c : t->columns())
        std::visit(
            [&](const auto& v) {
              using T = typename std::decay_t<decltype(v)>::value_type;
              if constexpr (std::is_same_v<T, std::string>)
                for (const auto& x : v) n += 32 + x.size();
              else
                n += sizeof(T) * v.size();
            },
            c.data());
  }
  return n;
}

void Cache::store_later(const std::string& key, h5::DatumMap outputs) {
  if (!enabled()) return;
  std::unique_lock lock(mu_);
  if (!writer_.joinable() && !stop_) {
    try {
      writer_ = std::thread([this] { write_queued(); });
    } catch (const std::system_error&) {
      stop_ = true;  // no thread to be had (a thread limit): every store is made at once
    }
  }
  if (stop_) {
    lock.unlock();
    if (std::string why = store(key, outputs); !why.empty()) {
      lock.lock();
      failed_.emplace_back(key, std::move(why));
    }
    return;
  }
  const std::size_t bytes = approx_bytes(outputs);
  // an entry larger than the bound waits for an empty queue, then goes alone
  written_.wait(lock,
                [&] { return queued_bytes_ == 0 || queued_bytes_ + bytes <= max_queued_bytes_; });
  if (!pending_.emplace(key, std::move(outputs)).second) return;
  queued_bytes_ += bytes;
  queue_.emplace_back(key, bytes);
  queued_.notify_one();
}

// The entry being written stays in pending_ (load() finds it) and is read here without the
// lock: nothing else changes or removes it meanwhile, and other keys' insertions into the map
// leave it in place.
void Cache::write_queued() {
  std::unique_lock lock(mu_);
  for (;;) {
    queued_.wait(lock, [this] { return stop_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopped, nothing left
    const auto [key, bytes] = queue_.front();
    const h5::DatumMap& entry = pending_.at(key);
    lock.unlock();
    std::string why = store(key, entry);
    lock.lock();
    queue_.pop_front();
    queued_bytes_ -= bytes;
    pending_.erase(key);
    if (!why.empty()) failed_.emplace_back(key, std::move(why));
    written_.notify_all();
  }
}

std::vector<std::pair<std::string, std::string>> Cache::drain() {
  std::unique_lock lock(mu_);
  written_.wait(lock, [this] { return queue_.empty(); });
  return std::exchange(failed_, {});
}

Cache::~Cache() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  queued_.notify_all();
  if (writer_.joinable()) writer_.join();  // writes what is queued, then returns
}

}  // namespace maic
