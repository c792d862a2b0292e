// How long a cache line takes to go from one core to another and back on this machine (not a
// test): two threads, pinned to CPUs A and B, hand a counter to each other N times through one
// atomic on its own cache line; prints the mean round trip. Every barrier and every line one
// thread writes and the other reads pays this, so a two-thread speed-up depends on it as much as
// on the code. On the two-vCPU VMs of docs/performance.md it has been seen to vary from run to
// run (the hypervisor places the vCPUs), which is why the compare scripts print it.
//   maic_core_round_trip [A B [N]]   (default 0 1 200000)
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>

namespace {

alignas(64) std::atomic<long> token{0};

bool pin(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof(set), &set) == 0;
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 2 ? std::atoi(argv[1]) : 0, b = argc > 2 ? std::atoi(argv[2]) : 1;
  const long n = argc > 3 ? std::atol(argv[3]) : 200000;
  bool pinned_b = true;
  std::thread other([&] {  // answers 2i + 1 with 2i + 2
    pinned_b = pin(b);
    for (long i = 0; i < n; ++i) {
      while (token.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      token.store(2 * i + 2, std::memory_order_release);
    }
  });
  const bool pinned_a = pin(a);
  const auto t0 = std::chrono::steady_clock::now();
  for (long i = 0; i < n; ++i) {
    token.store(2 * i + 1, std::memory_order_release);
    while (token.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto t1 = std::chrono::steady_clock::now();
  other.join();
  if (!pinned_a || !pinned_b) {
    std::fprintf(stderr, "maic_core_round_trip: cannot pin to CPUs %d and %d\n", a, b);
    return 1;
  }
  std::printf("core_round_trip_ns %.0f cpus %d %d\n",
              std::chrono::duration<double, std::nano>(t1 - t0).count() / static_cast<double>(n),
              a, b);
  return 0;
}
