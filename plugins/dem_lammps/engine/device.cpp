// Device: the translation of the device into LAMMPS commands, placement, the run and the
// gathered state. The per-step contact reading is in device_steps.cpp.
#include "engine/device.hpp"

#define LAMMPS_LIB_MPI 1
#include <lammps/library.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "engine/contact_models.hpp"
#include "engine/granular_coeffs.hpp"

namespace maic::dem_lammps {

void check_supported(const dem::Params& p) {
  if (p.model != dem::NormalModel::HertzMindlin)
    throw std::invalid_argument(
        "dem.lammps: contact_model '" + std::string(dem::normal_model_info(p.model).name) +
        "' is not in LAMMPS (its pair granular has no Walton-Braun law); dem.lammps runs "
        "hertz_mindlin only. Use dem.device for walton_braun");
  if (p.hamaker > 0.0)
    throw std::invalid_argument(
        "dem.lammps: van der Waals (hamaker > 0) is not in LAMMPS's pair "
        "granular in dem.device's form; set hamaker to 0 or use dem.device");
}

namespace {

dem::Params checked(dem::Params p) {
  check_supported(p);
  return p;
}

// fix external's callback: the Device is the pointer LAMMPS hands back
// An exception here leaves LAMMPS mid-step. On one rank it unwinds out of the `run` command to
// the caller (the Device is unusable after it); on several, the other ranks would wait in the
// next collective for ever, so the message is printed and the job aborted.
void step_callback(void* self, std::int64_t step, int nlocal, int* /*ids*/, double** /*x*/,
                   double** f) {
  auto* d = static_cast<Device*>(self);
  try {
    d->on_step(step, nlocal, f);
  } catch (const std::exception& e) {
    if (d->ranks() == 1) throw;
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    std::fprintf(stderr, "dem.lammps: rank %d stopped the run at step %lld: %s\n", rank,
                 static_cast<long long>(step), e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
}

std::string num(double v) {
  std::ostringstream os;
  os.precision(17);
  os << v;
  return os.str();
}

}  // namespace

Device::Device(dem::Params p, MPI_Comm comm, std::string log_path, ContactReading reading)
    : layout_(checked(std::move(p))),
      session_(std::make_unique<Session>(comm, std::move(log_path))),
      comm_(comm),
      field_(layout_.params().field),
      reading_(reading) {
  for (const auto& s : layout_.params().species) magnets_ = magnets_ || s.dipole != 0.0;
}

Device::~Device() = default;

void Device::insert_random(const std::vector<int>& counts, std::uint64_t seed, double phi_limit) {
  std::vector<dem::ParticleInit> parts;
  {
    dem::System placed(params());  // dem.device's placement, then dropped
    placed.insert_random(counts, seed, phi_limit);
    parts.resize(static_cast<std::size_t>(placed.size()));
    for (int i = 0; i < placed.size(); ++i) {
      const Eigen::Vector3d m = placed.dipole(i);  // a magnet's placed moment
      parts[i] = {placed.species_of(i), placed.position(i), placed.velocity(i), placed.omega(i),
                  m.norm() > 0.0 ? Eigen::Vector3d(m.normalized()) : Eigen::Vector3d(0, 0, 1)};
    }
  }
  start(parts);
}

void Device::insert(const std::vector<dem::ParticleInit>& particles) {
  const dem::Params& p = params();
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const auto& q = particles[k];
    if (q.species < 0 || q.species >= static_cast<int>(p.species.size()))
      throw std::invalid_argument("dem.lammps: particle " + std::to_string(k) +
                                  " names a species index out of range");
    // inside the walls: LAMMPS's box is wider than them, so it would keep such a sphere outside
    const double r = p.species[q.species].radius;
    if (!((q.x.array() - r >= p.box_lo.array()).all() &&
          (q.x.array() + r <= p.box_hi.array()).all()))
      throw std::invalid_argument("dem.lammps: particle " + std::to_string(k) +
                                  " does not lie inside the box's walls");
  }
  start(particles);
}

void Device::start(const std::vector<dem::ParticleInit>& parts) {
  if (n_ > 0) throw std::logic_error("dem.lammps: the particles are placed once");
  const dem::Params& p = params();
  const int ns = static_cast<int>(p.species.size());
  double rmax = 0.0;
  for (const auto& s : p.species) rmax = std::max(rmax, s.radius);
  const Eigen::Vector3d lo = p.box_lo.array() - 2.0 * rmax, hi = p.box_hi.array() + 2.0 * rmax;
  Session& s = *session_;
  s.command("units si");
  s.command("dimension 3");
  s.command("boundary f f f");
  // the moments ride on the dipole style, which the hybrid style asks a per-type mass of (a
  // placeholder: with the sphere style every atom's own mass is used)
  s.command(magnets_ ? "atom_style hybrid sphere dipole" : "atom_style sphere");
  s.command("atom_modify map array");
  s.command("comm_modify vel yes");  // pair granular needs the ghosts' velocities
  s.command("region box block " + num(lo.x()) + " " + num(hi.x()) + " " + num(lo.y()) + " " +
            num(hi.y()) + " " + num(lo.z()) + " " + num(hi.z()));
  s.command("create_box " + std::to_string(ns) + " box");
  n_ = static_cast<int>(parts.size());
  species_.resize(parts.size());
  for (std::size_t i = 0; i < parts.size(); ++i) species_[i] = parts[i].species;
  {  // every rank offers every atom, LAMMPS keeps each on the rank that owns its place
    std::vector<int> id(n_), type(n_);
    std::vector<double> x(3 * static_cast<std::size_t>(n_)), v(x.size());
    for (int i = 0; i < n_; ++i) {
      id[i] = i + 1;
      type[i] = parts[i].species + 1;
      for (int d = 0; d < 3; ++d) x[3 * i + d] = parts[i].x[d], v[3 * i + d] = parts[i].v[d];
    }
    lammps_create_atoms(s.handle(), n_, id.data(), type.data(), x.data(), v.data(), nullptr, 0);
  }
  const double created = lammps_get_natoms(s.handle());
  if (created != n_)
    throw std::runtime_error("dem.lammps: LAMMPS kept " + num(created) + " of " +
                             std::to_string(n_) + " particles (placed outside its box)");
  for (int t = 0; t < ns; ++t) {
    const std::string ty = std::to_string(t + 1);
    s.command("set type " + ty + " diameter " + num(2.0 * p.species[t].radius));
    s.command("set type " + ty + " density " +
              num(p.species[t].density));  // rmass = 4/3 pi r^3 rho
    s.command("group s" + ty + " type " + ty);
    if (magnets_) s.command("mass " + ty + " 1.0");
  }
  for (int i = 0; i < n_; ++i) {  // the magnets' moments [A m^2] in the space frame
    const double m = p.species[parts[i].species].dipole;
    if (m == 0.0) continue;
    const Eigen::Vector3d mu = m * parts[i].dipole_dir.normalized();
    s.command("set atom " + std::to_string(i + 1) + " dipole " + num(mu.x()) + " " + num(mu.y()) +
              " " + num(mu.z()));
  }
  std::vector<double> w(3 * static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i)
    for (int d = 0; d < 3; ++d) w[3 * i + d] = parts[i].omega[d];
  lammps_scatter_atoms(s.handle(), const_cast<char*>("omega"), 1, 3, w.data());
  define_contacts();
  s.command("timestep " + num(p.dt));
  s.command(magnets_ ? "fix integrate all nve/sphere update dipole"
                     : "fix integrate all nve/sphere");
  const double g = p.gravity.norm();
  if (g > 0.0)
    s.command("fix gravity all gravity " + num(g) + " vector " + num(p.gravity.x() / g) + " " +
              num(p.gravity.y() / g) + " " + num(p.gravity.z() / g));
  // after the walls, so that their contact arrays are current when it is called
  s.command("fix maic all external pf/callback 1 1");
  lammps_set_fix_external_callback(s.handle(), "maic", &step_callback, this);
  if (reading_ == ContactReading::Computes) {
    s.command("compute contacts all pair/local dist force p4 cutoff radius");
    s.command("compute contact_ids all property/local patom1 patom2 cutoff radius");
  }
  s.command("thermo 0");
}

// Every species pair's pair_coeff and every species' walls, from dem.device's coefficients.
void Device::define_contacts() {
  const dem::Params& p = params();
  const int ns = static_cast<int>(p.species.size());
  Session& s = *session_;
  s.command("pair_style granular");
  replica_.assign(static_cast<std::size_t>(ns * ns), {});
  for (int a = 0; a < ns; ++a)
    for (int b = a; b < ns; ++b) {
      const GranularCoeffs g = pair_granular(layout_.pair_coeffs(a, b), 0.3);
      s.command("pair_coeff " + std::to_string(a + 1) + " " + std::to_string(b + 1) + " " +
                granular_keywords(g));
      replica_[a * ns + b] = replica_[b * ns + a] = replica_coeffs(g);
    }
  s.command("neighbor " + num(p.skin) + " bin");
  if (reading_ == ContactReading::Computes) {
    // The pairs' neighbour list made again at every step: compute pair/local builds its own
    // list at every step, and single() finds a contact's tangential history only if that list
    // stores the pair with the same first atom as the pair style's list, which holds when both
    // are built from the same positions (docs/dem_lammps.md, "The collision log").
    s.command("neigh_modify delay 0 every 1 check no");
  } else {
    s.command("neigh_modify delay 0 every 1 check yes");
  }
  const char* axis[3] = {"xplane", "yplane", "zplane"};
  for (int a = 0; a < ns; ++a) {
    const std::string kw = granular_keywords(wall_granular(layout_.pair_coeffs(a, -1), 0.3));
    for (int d = 0; d < 3; ++d)
      s.command("fix wall" + std::to_string(a + 1) + "_" + std::to_string(d) + " s" +
                std::to_string(a + 1) + " wall/gran granular " + kw + " " + axis[d] + " " +
                num(p.box_lo[d]) + " " + num(p.box_hi[d]) + " contacts");
  }
}

void Device::run(long nsteps) {
  if (n_ == 0) throw std::logic_error("dem.lammps: place the particles before run()");
  if (nsteps <= 0) return;
  // `pre no` after the first run: the setup (lists, step-0 forces) is not repeated, so a run
  // split in parts is the same run
  session_->command("run " + std::to_string(nsteps) +
                    (steps_ > 0 ? " pre no post no" : " post no"));
  steps_ += nsteps;
  gather_collisions();
}

std::vector<Eigen::Vector3d> Device::gather(const char* name) const {
  std::vector<double> d(3 * static_cast<std::size_t>(n_));
  lammps_gather_atoms(session_->handle(), const_cast<char*>(name), 1, 3, d.data());
  std::vector<Eigen::Vector3d> out(static_cast<std::size_t>(n_));
  for (int i = 0; i < n_; ++i) out[i] = {d[3 * i], d[3 * i + 1], d[3 * i + 2]};
  return out;
}

int Device::local_particles() const {
  return *static_cast<int*>(lammps_extract_global(session_->handle(), "nlocal"));
}

std::vector<Eigen::Vector3d> Device::positions() const {
  return gather("x");
}
std::vector<Eigen::Vector3d> Device::velocities() const {
  return gather("v");
}
std::vector<Eigen::Vector3d> Device::omegas() const {
  return gather("omega");
}

}  // namespace maic::dem_lammps
