// Helpers shared by System's implementation files: the sphere's mass, the rule for the thread
// count, the OpenMP queries (one thread without OpenMP), and the clock of the timing-corrected
// split of the pairs.
#pragma once

#include <algorithm>
#include <chrono>

#include "engine/params.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::dem::detail {

inline constexpr double kPi = 3.14159265358979323846;

inline double sphere_mass(const Species& s) {
  return 4.0 / 3.0 * kPi * s.radius * s.radius * s.radius * s.density;
}

// Explicit Params::threads is honoured; the default (0) uses one thread per ~2000 particles up
// to the OpenMP maximum, since a parallel region costs more than a small system's step. The
// results do not depend on the count (see system.hpp).
inline int n_threads(const Params& p, int n) {
#ifdef _OPENMP
  if (p.threads > 0) return p.threads;
  return std::clamp(n / 2000, 1, omp_get_max_threads());
#else
  (void)p;
  (void)n;
  return 1;
#endif
}

inline int thread_num() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

inline int team_size() {
#ifdef _OPENMP
  return omp_get_num_threads();
#else
  return 1;
#endif
}

inline double now_seconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace maic::dem::detail
