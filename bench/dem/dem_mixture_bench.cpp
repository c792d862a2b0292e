// Timing driver for the thesis mixture of workflows/dem_mixture.yaml (not a test): 50 magnets
// (R 1.18 mm, 4700 kg/m^3, 0.26 emu, K1 1000 N/m) + 1000 PMMA hosts (R 100 um, 1190 kg/m^3,
// K1 100 N/m) in 2.5 x 2.5 x 6 cm, Walton–Braun + Walton friction (e 0.8, mu 0.5), walls
// K1 100 N/m, inserted at random in the bottom 1 cm (seed 1), settled with the field off for
// --t-on, then the solenoid field mu0 N I0 sin(2 pi f (t - t_on)) z with N 5600 /m, I0 5 A,
// f 60 Hz; gravity, collision log on: the engine settings the dem.device component uses.
//
//   maic_bench_dem_mixture [--dt S] [--t-on S] [--duration S] [--window S]
//                          [--threads T1,T2,...] [--rotate-all 0|1] [--save F] [--load F]
// --rotate-all 1: integrate the hosts' orientations too, as dem.device does when it writes
// trajectory frames (default 0, as the workflow runs). --save F: write the final state (System's
// checkpoint) to F; --load F: start from such a state instead of the insertion, and run
// --duration beyond its time (a late window of the run, e.g. for callgrind, without its start).
// For each thread count, runs from the insertion to --duration (simulated seconds) and prints,
// per --window of simulated time, the wall and CPU time per step; then the totals, the wall
// time projected to 1 s of simulated time, and a hash of the final state (equal for every
// thread count: the engine's results do not depend on it). The load average is printed with
// every line: several jobs may share the machine, so compare runs made side by side.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "engine/insertion.hpp"
#include "engine/system.hpp"
#include "state_hash.hpp"

using namespace maic::dem;

namespace {

Params mixture_params(double dt, double t_on, bool rotate_all) {
  Species mg, h;
  mg.name = "magnet";
  mg.radius = 1.18e-3;
  mg.density = 4700.0;
  mg.dipole = 2.6e-4;  // 0.26 emu
  mg.material.kn = 1000.0;
  h.name = "host";
  h.radius = 100e-6;
  h.density = 1190.0;
  h.material.kn = 100.0;
  for (Species* s : {&mg, &h}) {
    s->material.restitution = 0.8;
    s->material.friction = 0.5;
  }
  Params p;
  p.species = {mg, h};
  p.wall.kn = 100.0;
  p.wall.restitution = 0.8;
  p.wall.friction = 0.5;
  p.model = NormalModel::WaltonBraun;
  p.box_lo = Eigen::Vector3d::Zero();
  p.box_hi = Eigen::Vector3d(0.025, 0.025, 0.06);
  p.field.mode = FieldMode::Solenoid;
  p.field.turns_per_m = 5600.0;
  p.field.current = 5.0;
  p.field.frequency = 60.0;
  p.field.t_on = t_on;
  p.dt = dt;
  p.collision_log = true;
  p.rotate_all = rotate_all;
  return p;
}

double cpu_seconds() {  // process CPU time, all threads: less sensitive to other jobs than wall
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a;
  f >> a;
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  double dt = 0.5e-6, t_on = 0.1, duration = 0.2, window = 0.02;
  std::vector<int> threads{1, 2};
  bool rotate_all = false;  // as dem.device without trajectory frames (device_params.cpp)
  std::string save_path, load_path;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    auto next = [&]() -> std::string {
      if (k + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++k];
    };
    if (a == "--dt") {
      dt = std::stod(next());
    } else if (a == "--t-on") {
      t_on = std::stod(next());
    } else if (a == "--duration") {
      duration = std::stod(next());
    } else if (a == "--window") {
      window = std::stod(next());
    } else if (a == "--threads") {
      threads.clear();
      std::stringstream ss(next());
      std::string t;
      while (std::getline(ss, t, ',')) threads.push_back(std::stoi(t));
    } else if (a == "--rotate-all") {
      rotate_all = std::stoi(next()) != 0;
    } else if (a == "--save") {
      save_path = next();
    } else if (a == "--load") {
      load_path = next();
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  const long nwin = std::max(1L, std::lround(window / dt));
  const long ntotal = std::lround(duration / dt);
  for (int th : threads) {
    Params p = mixture_params(dt, t_on, rotate_all);
    p.threads = th;
    System sys(p);
    if (load_path.empty()) {
      insert_random_below(sys, {}, {50, 1000}, 1, 0.01);
    } else {
      std::ifstream in(load_path, std::ios::binary);
      if (!in) {
        std::cerr << "cannot read " << load_path << "\n";
        return 1;
      }
      sys.load(in);
    }
    double wall = 0.0, cpu = 0.0;
    for (long done = 0; done < ntotal;) {
      const long n = std::min(nwin, ntotal - done);
      const std::string l0 = loadavg();
      const std::size_t c0 = sys.collisions().size();
      const long b0 = sys.neighbour_builds();
      const double cp0 = cpu_seconds();
      const auto t0 = std::chrono::steady_clock::now();
      sys.run(n);
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const double c = cpu_seconds() - cp0;
      wall += w;
      cpu += c;
      done += n;
      std::printf(
          "threads=%d t=%.3f..%.3f s us_per_step=%.2f cpu_us_per_step=%.2f pairs=%zu "
          "contacts=%zu collisions=%zu builds=%ld load=%s\n",
          th, sys.time() - n * dt, sys.time(), 1e6 * w / n, 1e6 * c / n, sys.neighbour_pairs(),
          sys.contact_pairs().size(), sys.collisions().size() - c0, sys.neighbour_builds() - b0,
          l0.c_str());
      std::fflush(stdout);
    }
    std::printf(
        "total threads=%d steps=%ld dt=%g wall=%.2f s cpu=%.2f s us_per_step=%.2f "
        "projected_1s_wall_min=%.2f builds=%ld collisions=%zu hash=%016llx load=%s\n",
        th, ntotal, dt, wall, cpu, 1e6 * wall / ntotal, wall / duration / 60.0,
        sys.neighbour_builds(), sys.collisions().size(),
        static_cast<unsigned long long>(state_hash(sys)), loadavg().c_str());
    std::fflush(stdout);
    if (!save_path.empty()) {
      std::ofstream out(save_path, std::ios::binary);
      sys.save(out);
    }
  }
  return 0;
}
