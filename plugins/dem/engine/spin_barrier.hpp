// A barrier for the threads of one OpenMP team that spins briefly, then yields the core.
//
// Why not `#pragma omp barrier`: libgomp's default wait policy spins for ~300,000 iterations
// before sleeping, and OMP_WAIT_POLICY=PASSIVE sleeps at once (a futex round trip, ~20 us on the
// benchmark VM). A DEM step of ~1000 spheres takes ~50 us and needs two barriers, so the first
// wastes a core that another job (or our other thread, on an oversubscribed machine) needs —
// measured: 2 threads 10x slower than 1 at load 3–5 — and the second costs more than the step.
// Spinning ~1000 pauses (a few microseconds) and then yielding keeps the quiet-machine speed
// and degrades gracefully when the cores are shared.
#pragma once

#include <atomic>
#include <thread>

namespace maic::dem {

class SpinBarrier {
 public:
  SpinBarrier() = default;
  // copies start idle (a System may be copied or moved between runs, never during one)
  SpinBarrier(const SpinBarrier& o) : n_(o.n_) {}
  SpinBarrier& operator=(const SpinBarrier& o) {
    reset(o.n_);
    return *this;
  }
  void reset(int n) {
    n_ = n;
    count_.store(0, std::memory_order_relaxed);
  }
  // Every thread of the team calls it; returns when all have. Writes before it are visible
  // after it (acquire/release on the counter and the generation).
  void wait() {
    if (n_ <= 1) return;
    const unsigned gen = gen_.load(std::memory_order_acquire);
    if (count_.fetch_add(1, std::memory_order_acq_rel) == n_ - 1) {
      count_.store(0, std::memory_order_relaxed);
      gen_.fetch_add(1, std::memory_order_acq_rel);
      return;
    }
    for (int spin = 0; gen_.load(std::memory_order_acquire) == gen; ++spin) {
      if (spin < 1000) {
#if defined(__x86_64__) || defined(__i386__)
        __builtin_ia32_pause();
#endif
      } else {
        std::this_thread::yield();
      }
    }
  }

 private:
  alignas(64) std::atomic<int> count_{0};
  alignas(64) std::atomic<unsigned> gen_{0};
  int n_ = 1;
};

}  // namespace maic::dem
