// Magnet-magnet dipole cost against the number of magnets M: the all-pairs loop (no cutoff, the
// default) against the cutoff pair list (engine/dipole_pairs.hpp), in a box holding the thesis's
// 50 magnets per 37.5 cm^3 (the box scale-up of workflows/dem_magnets.yaml at constant magnets per
// volume), field on, no hosts, gravity on; Walton-Braun 1000 N/m, dt 1 us.
//   maic_bench_dem_dipole [--steps N] [--cutoff M] [--magnets M1,M2,...]
// prints per M: us per step with all pairs and with the cutoff list, the pair evaluations a step
// of each, and the ratio.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "engine/system.hpp"

using namespace maic::dem;

namespace {

Params magnets_params(int m, double cutoff) {
  Species mg;
  mg.name = "magnet";
  mg.radius = 1.18e-3;
  mg.density = 4700.0;
  mg.dipole = 2.6e-4;  // 0.26 emu
  mg.material.kn = 1000.0;
  Params p;
  p.species = {mg};
  p.wall.kn = 1000.0;
  p.model = NormalModel::WaltonBraun;
  // thesis box 2.5 x 2.5 x 6 cm for 50 magnets, all lengths scaled by (M / 50)^(1/3)
  const double s = std::cbrt(m / 50.0);
  p.box_lo = Eigen::Vector3d::Zero();
  p.box_hi = s * Eigen::Vector3d(0.025, 0.025, 0.06);
  p.field.mode = FieldMode::Solenoid;
  p.field.turns_per_m = 5600.0;
  p.field.current = 5.0;
  p.field.frequency = 60.0;
  p.dt = 1e-6;
  p.threads = 1;
  p.collision_log = false;
  p.dipole_cutoff = cutoff;
  return p;
}

double us_per_step(int m, double cutoff, long steps, std::size_t& pairs) {
  System sys(magnets_params(m, cutoff));
  sys.insert_random({m}, 1);
  sys.run(10);  // lists built
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(steps);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  pairs = sys.dipole_pairs();
  return 1e6 * s / static_cast<double>(steps);
}

}  // namespace

int main(int argc, char** argv) {
  long steps = 2000;
  double cutoff = 7.08e-3;  // 3 magnet diameters
  std::vector<int> ms = {50, 200, 800, 3200};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--steps" && k + 1 < argc) {
      steps = std::stol(argv[++k]);
    } else if (a == "--cutoff" && k + 1 < argc) {
      cutoff = std::stod(argv[++k]);
    } else if (a == "--magnets" && k + 1 < argc) {
      ms.clear();
      std::stringstream ss(argv[++k]);
      for (std::string t; std::getline(ss, t, ',');) ms.push_back(std::stoi(t));
    } else {
      std::fprintf(stderr,
                   "usage: maic_bench_dem_dipole [--steps N] [--cutoff M] [--magnets ...]\n");
      return 2;
    }
  }
  std::printf("| magnets | all pairs: us/step | pairs | cutoff %.3g m: us/step | pairs | ratio |\n",
              cutoff);
  std::printf("|---:|---:|---:|---:|---:|---:|\n");
  for (int m : ms) {
    std::size_t pa = 0, pc = 0;
    // the all-pairs loop at M = 3200 holds 5.1 M pairs (370 MB) and costs tens of ms a step
    const long n_all = m > 1000 ? std::max(steps / 20, 20L) : steps;
    const double ta = us_per_step(m, std::numeric_limits<double>::infinity(), n_all, pa);
    const double tc = us_per_step(m, cutoff, steps, pc);
    std::printf("| %d | %.1f | %zu | %.1f | %zu | %.2f |\n", m, ta, pa, tc, pc, ta / tc);
    std::fflush(stdout);
  }
  return 0;
}
