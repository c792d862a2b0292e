// MD engine benchmark driver (not a test): the LAMMPS anchor systems of
// the anchors' md decks (same lattice, cutoff 2.5, skin 0.3, dt 0.005, NVE).
//   maic_bench_md spheres R SHIFT NSTEPS   two fcc(0.8442) spheres of radius R lattice units,
//                                          centres SHIFT apart, sphere 2 at vx = -0.5
//   maic_bench_md bulk N NSTEPS            periodic N^3-cell fcc(0.8442) block, T* = 3.0
// Threads: OMP_NUM_THREADS. Kernel: MAIC_MD_KERNEL = auto (default) | atom | cluster | avx2 | avx512
// (core.hpp). Prints one line: atoms steps seconds us/atom-step builds pairs kernel dE/E state
// (a hash of the final positions and velocities: the same bits, the same hash).
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "engine/core.hpp"

using namespace maic::md;

// FNV-1a of the positions' and velocities' bytes: a change that must keep the bits keeps this.
static std::uint64_t state_hash(const Simulation& sim) {
  std::uint64_t h = 1469598103934665603ull;
  for (const auto* v : {&sim.positions(), &sim.velocities()})
    for (const double x : *v) {
      unsigned char b[sizeof x];
      std::memcpy(b, &x, sizeof x);
      for (const unsigned char c : b) h = (h ^ c) * 1099511628211ull;
    }
  return h;
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s spheres R SHIFT NSTEPS | bulk N NSTEPS\n", argv[0]);
    return 2;
  }
  const std::string mode = argv[1];
  const double a = std::cbrt(4.0 / 0.8442);  // LAMMPS "lattice fcc 0.8442"
  const double basis[4][3] = {{0, 0, 0}, {0, .5, .5}, {.5, 0, .5}, {.5, .5, 0}};
  std::vector<double> pos, vel;
  MDParams md;
  if (const char* k = std::getenv("MAIC_MD_KERNEL")) md.kernel = parse_kernel(k);
  if (const char* s = std::getenv("MAIC_MD_OUTER_SKIN")) md.outer_skin = std::atof(s);
  if (const char* s = std::getenv("MAIC_MD_SKIN")) md.skin = std::atof(s);
  long nsteps = 0;
  if (mode == "spheres" && argc >= 5) {
    const double R = std::atof(argv[2]);
    const int shift = std::atoi(argv[3]);
    nsteps = std::atol(argv[4]);
    const int m = static_cast<int>(R) + 2;
    for (int s = 0; s < 2; ++s)
      for (int i = -m; i <= m; ++i)
        for (int j = -m; j <= m; ++j)
          for (int k = -m; k <= m; ++k)
            for (const auto& b : basis) {
              const double x = i + b[0] - 0.25, y = j + b[1] - 0.25, z = k + b[2] - 0.25;
              if (x * x + y * y + z * z > R * R) continue;
              pos.insert(pos.end(), {a * (x + 0.25 + s * shift), a * (y + 0.25), a * (z + 0.25)});
              vel.insert(vel.end(), {s == 1 ? -0.5 : 0.0, 0.0, 0.0});
            }
  } else if (mode == "bulk" && argc >= 4) {
    const int n = std::atoi(argv[2]);
    nsteps = std::atol(argv[3]);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k)
          for (const auto& b : basis)
            pos.insert(pos.end(), {a * (i + b[0]), a * (j + b[1]), a * (k + b[2])});
    md.box = {true, n * a};
    // Gaussian velocities, zero total momentum, scaled to T* = 3.0 with 3N - 3 dof (as LAMMPS)
    std::mt19937_64 rng(87287);
    std::normal_distribution<double> g(0.0, 1.0);
    vel.resize(pos.size());
    for (auto& v : vel) v = g(rng);
    const int na = static_cast<int>(pos.size() / 3);
    double c[3] = {0, 0, 0}, ke = 0;
    for (int i = 0; i < na; ++i)
      for (int d = 0; d < 3; ++d) c[d] += vel[3 * i + d] / na;
    for (int i = 0; i < na; ++i)
      for (int d = 0; d < 3; ++d) ke += std::pow(vel[3 * i + d] -= c[d], 2);
    const double s = std::sqrt(3.0 * (3.0 * na - 3.0) / ke);
    for (auto& v : vel) v *= s;
  } else {
    std::fprintf(stderr, "bad arguments\n");
    return 2;
  }
  Simulation sim(pos, vel, md);
  const double e0 = sim.potential_energy() + sim.kinetic_energy();
  const long b0 = sim.list_builds();
  // CPU time of the process too (all threads): on a shared machine it excludes the time other
  // jobs held the cores, so A/B comparisons of one-thread runs are steadier than by wall time.
  const auto cpu = [] {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  };
  const double c0 = cpu();
  const auto t0 = std::chrono::steady_clock::now();
  sim.run(nsteps);
  const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double csec = cpu() - c0;
  const double e1 = sim.potential_energy() + sim.kinetic_energy();
  const double pairs = static_cast<double>(sim.pairs_evaluated());
  std::printf(
      "atoms %d steps %ld threads %d seconds %.4f us_per_atom_step %.4f builds %ld "
      "prunes %ld cpu_us_per_atom_step %.4f pairs_per_atom %.2f kernel %s dE/E %.2e state "
      "%016llx\n",
      sim.size(), nsteps, sim.threads(), sec, 1e6 * sec / (double(sim.size()) * nsteps),
      sim.list_builds() - b0, sim.list_prunes(), 1e6 * csec / (double(sim.size()) * nsteps),
      pairs / sim.size(), maic::md::kernel_name(sim.kernel()), (e1 - e0) / std::abs(e0),
      static_cast<unsigned long long>(state_hash(sim)));
  return 0;
}
