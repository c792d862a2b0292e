// DEM engine benchmark driver (not a test): reads a LAMMPS/LIGGGHTS "Atoms # sphere" data file
// (id type diameter density x y z [+ Velocities]), runs Hertz–Mindlin with the anchors' settings
// (E = 5e6 Pa, nu = 0.3, e = 0.8 with the LIGGGHTS damping form, mu = 0.5, gravity 9.81 -z,
// 6 walls, skin 1e-4 m, dt 1e-6 s), settles for NSETTLE steps, checkpoints, then times NTIME
// steps for each thread count from the same checkpoint. --write FILE writes the settled state
// (positions, velocities, angular velocities; the same data-file format, full precision) so that
// LIGGGHTS can start from the same bed (compare_liggghts.sh).
// Orientations are integrated for the magnets only (Params::rotate_all = false), since LIGGGHTS'
// nve/sphere does not track them either; --rotate-all integrates every sphere's.
// --untimed-setup runs one step before the timed ones, untimed: the neighbour build and the
// first forces after the load then stay out of the time, as LIGGGHTS's and LAMMPS's "Loop
// time" leaves out their setup (the list build and the forces of step 0, done by Verlet::setup
// before the loop starts). The hash is then that of NTIME + 1 steps.
//   maic_bench_dem DATA NSETTLE NTIME [--write FILE] [--rotate-all] [--untimed-setup] THREADS...
// Output, one line per thread count:
//   threads=T particles=N steps=S seconds=X us_per_particle_step=Y contacts_per_particle=C
#include <chrono>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "engine/system.hpp"
#include "state_hash.hpp"

using namespace maic::dem;

namespace {
double cpu_seconds() {  // process CPU time, all threads: less sensitive to other jobs than wall
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The command line: DATA NSETTLE NTIME [--write FILE] [--rotate-all] [--untimed-setup] THREADS...
struct Options {
  std::string data;
  long nsettle = 0, ntime = 0;
  std::vector<int> threads;
  std::string write_to;
  bool rotate_all = false;
  bool untimed_setup = false;
};

Options parse_options(int argc, char** argv) {
  Options o;
  o.data = argv[1];
  o.nsettle = std::stol(argv[2]), o.ntime = std::stol(argv[3]);
  for (int k = 4; k < argc; ++k) {
    if (std::string(argv[k]) == "--write" && k + 1 < argc)
      o.write_to = argv[++k];
    else if (std::string(argv[k]) == "--rotate-all")
      o.rotate_all = true;
    else if (std::string(argv[k]) == "--untimed-setup")
      o.untimed_setup = true;
    else
      o.threads.push_back(std::stoi(argv[k]));
  }
  return o;
}

// The anchors' settings (see the header): Hertz–Mindlin with the LIGGGHTS damping form.
Params bench_params(bool rotate_all) {
  Params p;
  p.model = NormalModel::HertzMindlin;
  p.damping = HertzDamping::Liggghts;
  p.dt = 1e-6;
  p.skin = 1e-4;
  p.collision_log = false;
  p.rotate_all = rotate_all;
  p.dt_safety = 20.0;
  p.v_ref = 0.5;  // impact speeds in the settling / dense cases stay below ~0.5 m/s
  return p;
}

// The spheres of a data file: one species per atom type (type 1 "big", the others
// "small<type>"), in the order the types first appear.
struct Bed {
  std::vector<ParticleInit> init;
  std::map<int, int> type_species;  // atom type -> index into Params::species
};

// Reads the box into p, the atom types into p.species (material `mat`) and the atoms.
Bed read_data(std::istream& in, Params& p, const Material& mat) {
  Bed bed;
  std::vector<ParticleInit>& init = bed.init;
  std::map<int, int>& type_species = bed.type_species;
  std::string line;
  std::map<int, std::size_t> id_index;
  enum { kNone, kAtoms, kVel } sec = kNone;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    double a, b;
    std::string w1, w2;
    if (line.find("xlo xhi") != std::string::npos) {
      ls >> a >> b;
      p.box_lo.x() = a;
      p.box_hi.x() = b;
      continue;
    }
    if (line.find("ylo yhi") != std::string::npos) {
      ls >> a >> b;
      p.box_lo.y() = a;
      p.box_hi.y() = b;
      continue;
    }
    if (line.find("zlo zhi") != std::string::npos) {
      ls >> a >> b;
      p.box_lo.z() = a;
      p.box_hi.z() = b;
      continue;
    }
    if (line.rfind("Atoms", 0) == 0) {
      sec = kAtoms;
      continue;
    }
    if (line.rfind("Velocities", 0) == 0) {
      sec = kVel;
      continue;
    }
    int id = 0, type = 0;
    if (sec == kAtoms) {
      double d, rho, x, y, z;
      if (!(ls >> id >> type >> d >> rho >> x >> y >> z)) continue;
      if (!type_species.count(type)) {
        Species s;
        s.name = type == 1 ? "big" : "small" + std::to_string(type);
        s.radius = 0.5 * d;
        s.density = rho;
        s.material = mat;
        type_species[type] = static_cast<int>(p.species.size());
        p.species.push_back(s);
      }
      ParticleInit pi;
      pi.species = type_species[type];
      pi.x = Eigen::Vector3d(x, y, z);
      id_index[id] = init.size();
      init.push_back(pi);
    } else if (sec == kVel) {
      double vx, vy, vz, wx = 0, wy = 0, wz = 0;
      if (!(ls >> id >> vx >> vy >> vz)) continue;
      ls >> wx >> wy >> wz;
      init.at(id_index.at(id)).v = Eigen::Vector3d(vx, vy, vz);
      init.at(id_index.at(id)).omega = Eigen::Vector3d(wx, wy, wz);
    }
  }
  return bed;
}

// The settled state in the same data-file format, at full precision, for LIGGGHTS to start
// from (compare_liggghts.sh). False when the file cannot be written.
bool write_data(const std::string& path, const System& sys, const Params& p, const Bed& bed,
                long nsettle, const std::string& source) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) return false;
  std::fprintf(f, "settled by maic_bench_dem: %ld steps from %s\n\n%d atoms\n%zu atom types\n\n",
               nsettle, source.c_str(), sys.size(), p.species.size());
  std::fprintf(
      f, "%.17g %.17g xlo xhi\n%.17g %.17g ylo yhi\n%.17g %.17g zlo zhi\n\nAtoms # sphere\n\n",
      p.box_lo.x(), p.box_hi.x(), p.box_lo.y(), p.box_hi.y(), p.box_lo.z(), p.box_hi.z());
  std::map<int, int> species_type;
  for (const auto& [type, s] : bed.type_species) species_type[s] = type;
  for (int i = 0; i < sys.size(); ++i) {
    const Species& s = p.species[sys.species_of(i)];
    const auto& x = sys.position(i);
    std::fprintf(f, "%d %d %.17g %.17g %.17g %.17g %.17g\n", i + 1, species_type[sys.species_of(i)],
                 2.0 * s.radius, s.density, x.x(), x.y(), x.z());
  }
  std::fprintf(f, "\nVelocities\n\n");
  for (int i = 0; i < sys.size(); ++i) {
    const auto &v = sys.velocity(i), &w = sys.omega(i);
    std::fprintf(f, "%d %.17g %.17g %.17g %.17g %.17g %.17g\n", i + 1, v.x(), v.y(), v.z(), w.x(),
                 w.y(), w.z());
  }
  std::fclose(f);
  return true;
}

// Settles the bed and prints its state; the checkpoint every timing starts from, or nullopt when
// --write cannot write its file.
std::optional<std::string> settle(const Params& p, const Bed& bed, const Options& o) {
  std::stringstream ckpt;
  System sys(p);
  sys.insert(bed.init);
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(o.nsettle);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "settle: particles=%d steps=%ld seconds=%.3f contacts_per_particle=%.3f mean_z=%.5f "
      "ke=%.4e\n",
      sys.size(), o.nsettle, s, 2.0 * static_cast<double>(sys.contact_pairs().size()) / sys.size(),
      [&] {
        double z = 0;
        for (int i = 0; i < sys.size(); ++i) z += sys.position(i).z();
        return z / sys.size();
      }(),
      sys.kinetic_energy());
  sys.save(ckpt);
  if (!o.write_to.empty() && !write_data(o.write_to, sys, p, bed, o.nsettle, o.data)) {
    std::cerr << "cannot write " << o.write_to << "\n";
    return std::nullopt;
  }
  return ckpt.str();
}

// Times NTIME steps at `threads` from the checkpoint and prints one line, with the state's hash.
void time_steps(const Params& p, const std::string& blob, long ntime, int threads,
                bool untimed_setup) {
  Params q = p;
  q.threads = threads;
  System sys(q);
  std::istringstream is(blob);
  sys.load(is);
  if (untimed_setup) sys.run(1);
  const long b0 = sys.neighbour_builds();
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(ntime);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = cpu_seconds() - c0;
  const double cpp = 2.0 * static_cast<double>(sys.contact_pairs().size()) / sys.size();
  std::printf(
      "threads=%d particles=%d steps=%ld seconds=%.4f us_per_particle_step=%.4f "
      "cpu_us_per_particle_step=%.4f contacts_per_particle=%.3f "
      "neighbour_pairs_per_particle=%.3f builds=%ld hash=%016llx\n",
      threads, sys.size(), ntime, s, 1e6 * s / (static_cast<double>(ntime) * sys.size()),
      1e6 * cpu / (static_cast<double>(ntime) * sys.size()), cpp,
      static_cast<double>(sys.neighbour_pairs()) / sys.size(), sys.neighbour_builds() - b0,
      static_cast<unsigned long long>(state_hash(sys)));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 5) {
    std::cerr << "usage: maic_bench_dem DATA NSETTLE NTIME THREADS...\n";
    return 2;
  }
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << "cannot open " << argv[1] << "\n";
    return 2;
  }
  const Options o = parse_options(argc, argv);
  Params p = bench_params(o.rotate_all);
  Material mat;  // defaults: E 5e6, nu 0.3, e 0.8, mu 0.5
  p.wall = mat;
  const Bed bed = read_data(in, p, mat);
  p.threads = 1;  // settle on one thread (fastest on a loaded 2-core machine)
  const std::optional<std::string> blob = settle(p, bed, o);
  if (!blob) return 2;
  for (int th : o.threads) time_steps(p, *blob, o.ntime, th, o.untimed_setup);
  return 0;
}
