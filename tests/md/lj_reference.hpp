// Independent references for the md engine tests: random configurations and an O(N^2)
// truncated-shifted Lennard-Jones sum (Jones 1924; shift as Allen & Tildesley 1987 sec. 5.2.3)
// written without the engine's code.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace maic::md {

// Random configuration with no pair closer than dmin (rejection sampling), in a cube of edge L.
// periodic = true: the minimum distance is checked with minimum images.
inline std::vector<double> random_config(int n, double L, double dmin, std::uint64_t seed,
                                         bool periodic = false) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, L);
  std::vector<double> p;
  while (static_cast<int>(p.size()) < 3 * n) {
    const double x = u(rng), y = u(rng), z = u(rng);
    bool ok = true;
    for (std::size_t j = 0; j < p.size() && ok; j += 3) {
      double dx = x - p[j], dy = y - p[j + 1], dz = z - p[j + 2];
      if (periodic) {
        dx -= L * std::round(dx / L);
        dy -= L * std::round(dy / L);
        dz -= L * std::round(dz / L);
      }
      ok = dx * dx + dy * dy + dz * dz >= dmin * dmin;
    }
    if (ok) p.insert(p.end(), {x, y, z});
  }
  return p;
}

// Brute-force O(N^2) truncated-shifted LJ, written independently of the engine.
struct Brute {
  double e = 0.0;
  std::vector<double> f;
};
inline Brute brute_force(const std::vector<double>& p, double rc, double L /*0 = open*/) {
  const int n = static_cast<int>(p.size() / 3);
  Brute b;
  b.f.assign(p.size(), 0.0);
  const double ec = 4.0 * (std::pow(rc, -12) - std::pow(rc, -6));
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) {
      double d[3];
      for (int k = 0; k < 3; ++k) {
        d[k] = p[3 * i + k] - p[3 * j + k];
        if (L > 0) d[k] -= L * std::round(d[k] / L);
      }
      const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
      if (r >= rc) continue;
      b.e += 4.0 * (std::pow(r, -12) - std::pow(r, -6)) - ec;
      const double fr = (48.0 * std::pow(r, -13) - 24.0 * std::pow(r, -7)) / r;
      for (int k = 0; k < 3; ++k) {
        b.f[3 * i + k] += fr * d[k];
        b.f[3 * j + k] -= fr * d[k];
      }
    }
  return b;
}

}  // namespace maic::md
