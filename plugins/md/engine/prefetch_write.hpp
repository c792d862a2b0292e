// A prefetch that asks for a cache line in a writable state (PREFETCHW), for the loops that
// store to lines the other thread's kernel read: without it each such store waits for the
// other core's copy to be invalidated, one after another (the update in core_slots.cpp; tried
// on the force buffers before they are zeroed, it gave nothing there).
#pragma once

#if defined(__x86_64__) || defined(__i386__)
#include <cpuid.h>
#endif

namespace maic::md {

// CPUID 0x80000001, ECX bit 8. Not in the x86-64 baseline (GCC's __builtin_prefetch(p, 1)
// emits it only with -mprfchw), so it is asked for at run time; AMD has it since the K6, Intel
// since Broadwell.
inline bool cpu_has_prefetchw() {
#if defined(__x86_64__) || defined(__i386__)
  unsigned a = 0, b = 0, c = 0, d = 0;
  return __get_cpuid(0x80000001u, &a, &b, &c, &d) && (c & (1u << 8)) != 0;
#else
  return false;
#endif
}
inline const bool kPrefetchW = cpu_has_prefetchw();

// Asks for the line of p to be written soon (no effect on the values, so none on the bits).
inline void prefetch_for_write(const double* p) {
#if defined(__x86_64__) || defined(__i386__)
  if (kPrefetchW) asm volatile("prefetchw %0" ::"m"(*p));
#else
  __builtin_prefetch(p, 1);
#endif
}

}  // namespace maic::md
