// Timing driver for the thesis mixture of workflows/dem_mixture.yaml (not a test): 50 magnets
// (R 1.18 mm, 4700 kg/m^3, 0.26 emu, K1 1000 N/m) + 1000 PMMA hosts (R 100 um, 1190 kg/m^3,
// K1 100 N/m) in 2.5 x 2.5 x 6 cm, Walton–Braun + Walton friction (e 0.8, mu 0.5), walls
// K1 100 N/m, solenoid field mu0 N I0 sin(2 pi f t) z with N 5600 /m, I0 5 A, f 60 Hz, gravity,
// collision log on, diagnostics every 2 ms: the engine settings the dem.device component uses.
//
//   maic_bench_dem_mixture [--dt S] [--settle STEPS] [--ckpt FILE] [--time STEPS]
//                          [--threads T1,T2,...] [--no-log] [--no-dipole]
// Settles from the seeded random insertion (seed 1) for --settle steps on one thread, or loads
// --ckpt if that file exists (and writes it after settling otherwise), then runs --time steps
// from the same state for each thread count. Prints per thread count: us per step, the projected
// wall time of 1 s of simulated time at dt, contacts and neighbour pairs, and the load average.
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

#include "engine/system.hpp"

using namespace maic::dem;

namespace {

Params mixture_params(double dt, bool log, bool dipole) {
  Species mg, h;
  mg.name = "magnet";
  mg.radius = 1.18e-3;
  mg.density = 4700.0;
  mg.dipole = dipole ? 2.6e-4 : 0.0;  // 0.26 emu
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
  p.dt = dt;
  p.collision_log = log;
  return p;
}

double
cpu_seconds() {  // process CPU time: all threads (less sensitive to other jobs than wall time)
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// FNV-1a over the positions, velocities and angular velocities: equal hashes = bitwise-equal states
std::uint64_t state_hash(const System& s) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const Eigen::Vector3d& v) {
    unsigned char b[sizeof(double) * 3];
    std::memcpy(b, v.data(), sizeof b);
    for (unsigned char c : b) h = (h ^ c) * 1099511628211ull;
  };
  for (int i = 0; i < s.size(); ++i) {
    mix(s.position(i));
    mix(s.velocity(i));
    mix(s.omega(i));
  }
  return h;
}

std::string loadavg() {
  std::ifstream f("/proc/loadavg");
  std::string a, b, c;
  f >> a >> b >> c;
  return a + " " + b + " " + c;
}

}  // namespace

int main(int argc, char** argv) {
  double dt = 0.3e-6;
  long nsettle = 0, ntime = 20000;
  std::string ckpt;
  std::vector<int> threads{1, 2};
  bool log = true, dipole = true;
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
    } else if (a == "--settle") {
      nsettle = std::stol(next());
    } else if (a == "--time") {
      ntime = std::stol(next());
    } else if (a == "--ckpt") {
      ckpt = next();
    } else if (a == "--threads") {
      threads.clear();
      std::stringstream ss(next());
      std::string t;
      while (std::getline(ss, t, ',')) threads.push_back(std::stoi(t));
    } else if (a == "--no-log") {
      log = false;
    } else if (a == "--no-dipole") {
      dipole = false;
    } else {
      std::cerr << "unknown argument " << a << "\n";
      return 2;
    }
  }
  const Params p = mixture_params(dt, log, dipole);
  std::string blob;
  if (!ckpt.empty()) {
    std::ifstream in(ckpt, std::ios::binary);
    if (in) blob.assign(std::istreambuf_iterator<char>(in), {});
  }
  if (blob.empty()) {
    Params q = p;
    q.threads = 1;
    System sys(q);
    sys.insert_random({50, 1000}, 1);
    sys.set_diagnostics(static_cast<int>(2e-3 / dt + 0.5), 5);
    const auto t0 = std::chrono::steady_clock::now();
    sys.run(nsettle);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("settle: steps=%ld t=%.4f s seconds=%.2f collisions=%zu load=%s\n", nsettle,
                sys.time(), s, sys.collisions().size(), loadavg().c_str());
    std::ostringstream os;
    sys.save(os);
    blob = os.str();
    if (!ckpt.empty()) std::ofstream(ckpt, std::ios::binary) << blob;
  }
  for (int th : threads) {
    Params q = p;
    q.threads = th;
    System sys(q);
    std::istringstream is(blob);
    sys.load(is);
    const long b0 = sys.neighbour_builds();
    const std::size_t c0 = sys.collisions().size();
    const std::string l0 = loadavg();
    const double c0s = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    sys.run(ntime);
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu_us = 1e6 * (cpu_seconds() - c0s) / static_cast<double>(ntime);
    const double us = 1e6 * s / static_cast<double>(ntime);
    std::printf(
        "threads=%d t=%.4f..%.4f s steps=%ld us_per_step=%.2f cpu_us_per_step=%.2f "
        "us_per_particle_step=%.4f "
        "projected_1s_min=%.1f contacts=%zu neighbour_pairs=%zu builds=%ld collisions=%zu "
        "load=%s..%s hash=%016llx\n",
        th, sys.time() - ntime * dt, sys.time(), ntime, us, cpu_us, us / sys.size(),
        us * 1e-6 / dt / 60.0, sys.contact_pairs().size(), sys.neighbour_pairs(),
        sys.neighbour_builds() - b0, sys.collisions().size() - c0, l0.c_str(), loadavg().c_str(),
        static_cast<unsigned long long>(state_hash(sys)));
    std::fflush(stdout);
  }
  return 0;
}
