// A bed of N glass beads (1 mm, Hertz–Mindlin, gravity) on a simple cubic lattice whose
// neighbours touch (spacing 1 - 1e-4 diameters: six contacts a bead, as the dense bed of
// bench/dem), under gravity, run for a number of steps, on dem_lammps::Device (LAMMPS's library,
// over the ranks of MPI_COMM_WORLD) or on dem::System (maic's engine, OpenMP threads): time per
// particle-step of the steps after the first (LAMMPS's setup and our list build out of the
// timing, as LAMMPS's "Loop time" leaves its setup out), peak memory per sphere (VmHWM summed
// over the ranks), collisions logged. Not a test: bench/dem_lammps/scale.sh runs it side by side
// (docs/scaling.md).
//
// Usage: maic_bench_dem_lammps lammps|maic N steps
#include <mpi.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "engine/device.hpp"
#include "engine/system.hpp"

using namespace maic;

namespace {

double peak_rss_bytes() {  // VmHWM of this process
  std::ifstream in("/proc/self/status");
  std::string key;
  while (in >> key) {
    if (key == "VmHWM:") {
      double kb = 0;
      in >> kb;
      return kb * 1024.0;
    }
    std::getline(in, key);
  }
  return 0.0;
}

struct Bed {
  dem::Params p;
  std::vector<dem::ParticleInit> beads;
};

Bed bed(long n) {
  Bed b;
  dem::Params& p = b.p;
  dem::Species s;
  s.name = "glass";
  s.radius = 0.5e-3;
  s.density = 2500.0;
  s.material = {1e7, 0.3, 0.6, 0.4, 0.0};
  p.species = {s};
  p.wall = s.material;
  p.model = dem::NormalModel::HertzMindlin;
  const int nx = static_cast<int>(std::ceil(std::cbrt(n / 2.0)));
  const int nz = static_cast<int>((n + long(nx) * nx - 1) / (long(nx) * nx));
  const double d = 2.0 * s.radius * (1.0 - 1e-4);  // touching neighbours
  p.box_lo = Eigen::Vector3d::Zero();
  // the box just holds the lattice: LAMMPS splits the box, not the beads, among its ranks
  p.box_hi = {nx * d + 2 * s.radius, nx * d + 2 * s.radius, nz * d + 2 * s.radius};
  p.dt = 1e-6;
  p.skin = 1e-4;
  for (long k = 0; k < n; ++k) {
    const long i = k % nx, j = (k / nx) % nx, l = k / (long(nx) * nx);
    dem::ParticleInit q;
    q.x = {s.radius + i * d, s.radius + j * d, s.radius + l * d};
    b.beads.push_back(q);
  }
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  if (argc < 4) {
    std::fprintf(stderr, "usage: %s lammps|maic N steps\n", argv[0]);
    return 2;
  }
  const std::string backend = argv[1];
  const long n = std::atol(argv[2]), steps = std::atol(argv[3]);
  if (!(backend == "lammps" || backend == "maic") || n < 1 || n > 100000000 || steps < 1) {
    std::fprintf(stderr, "%s: backend lammps|maic, N in [1, 1e8], steps >= 1\n", argv[0]);
    return 2;
  }
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  const Bed b = bed(n);
  const dem::Params& p = b.p;
  double seconds = 0.0;
  std::size_t collisions = 0;
  auto timed = [&](auto&& run) {
    MPI_Barrier(MPI_COMM_WORLD);
    const auto t0 = std::chrono::steady_clock::now();
    run();
    MPI_Barrier(MPI_COMM_WORLD);
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  if (backend == "lammps") {
    dem_lammps::Device d(p, MPI_COMM_WORLD);
    d.insert(b.beads);
    d.run(1);
    timed([&] { d.run(steps); });
    collisions = d.collisions().size();
  } else {
    dem::System s(p);
    s.insert(b.beads);
    s.run(1);
    timed([&] { s.run(steps); });
    collisions = s.collisions().size();
  }
  double rss = peak_rss_bytes(), total = 0.0;
  MPI_Reduce(&rss, &total, 1, MPI_DOUBLE, MPI_SUM, 0, MPI_COMM_WORLD);
  if (rank == 0)
    std::printf(
        "backend=%s ranks=%d particles=%ld steps=%ld seconds=%.4f us_per_particle_step=%.4f "
        "bytes_per_sphere=%.0f collisions=%zu\n",
        backend.c_str(), ranks, n, steps, seconds, 1e6 * seconds / (double(n) * steps),
        total / double(n), collisions);
  MPI_Finalize();
  return 0;
}
