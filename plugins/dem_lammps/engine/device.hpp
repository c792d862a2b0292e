// The MAIC device of dem.device (dem::Params: box and walls, species and their materials, pair
// overrides, gravity, time step) run on LAMMPS's library over the ranks of a communicator, with
// dem.device's collision log (dem::CollisionRecord) built at every step.
//
// The translation (docs/dem_lammps.md): spheres as `atom_style sphere`, Hertz–Mindlin as
// `pair_style granular` with every pair's coefficients given explicitly (granular_coeffs.hpp),
// the six box walls as `fix wall/gran granular`, one per species and axis (a wall's E* depends
// on the species' material), gravity as `fix gravity`, `fix nve/sphere`. The contacts of every
// step are read in a `fix external` callback: the pairs over pair granular's own neighbour list
// with a replica of its force law (granular_replica.hpp), or through `compute pair/local` with
// `compute property/local` (ContactReading), and the walls from their per-atom contact arrays.
//
// Magnets (species with a dipole moment) and the coil's field: `atom_style hybrid sphere
// dipole` carries each magnet's moment, which `fix nve/sphere update dipole` turns with the
// sphere; their forces and torques on each other (point dipoles) and the field's torque m x B
// and gradient force grad(m.B) are dem.device's own (magnetics.hpp), added in the same
// callback (device_magnets.cpp) on every rank from every magnet's position and moment.
//
// Not in this version, refused by check_supported() before LAMMPS starts: Walton–Braun (not in
// LAMMPS), van der Waals.
#pragma once

#include <mpi.h>

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/contact_tracker.hpp"
#include "engine/granular_replica.hpp"
#include "engine/lammps_session.hpp"
#include "engine/magnetics.hpp"
#include "engine/system.hpp"

namespace maic::dem_lammps {

// Throws std::invalid_argument naming what LAMMPS (or this backend) lacks.
void check_supported(const dem::Params& p);

// How the pair contacts are read each step: over the pair style's own neighbour list with a
// replica of its force law (granular_replica.hpp; the default), or through compute pair/local
// and property/local, LAMMPS's own single(), which needs the list rebuilt at every step and two
// more builds a step (~5x the run time on a small bed): kept to check the replica against.
enum class ContactReading { PairList, Computes };

class Device {
 public:
  // Collective over comm. log_path: LAMMPS's log ("" : a temporary file).
  Device(dem::Params p, MPI_Comm comm, std::string log_path = "",
         ContactReading reading = ContactReading::PairList);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  // Placement: dem::System's own (the same seed gives dem.device's positions), then LAMMPS's
  // atoms from it. Call one of them once, before run(); collective, with the same arguments on
  // every rank.
  void insert_random(const std::vector<int>& counts, std::uint64_t seed, double phi_limit = 0.3);
  void insert(const std::vector<dem::ParticleInit>& particles);

  void run(long nsteps);  // collective

  int size() const { return n_; }
  double time() const { return static_cast<double>(steps_) * params().dt; }
  long steps() const { return steps_; }
  const dem::Params& params() const { return layout_.params(); }
  int ranks() const { return session_->ranks(); }
  int lammps_version() const { return session_->version(); }
  int local_particles() const;  // the particles this rank owns now
  // Every rank's, ordered by particle index (the order of insertion).
  std::vector<Eigen::Vector3d> positions() const;
  std::vector<Eigen::Vector3d> velocities() const;
  std::vector<Eigen::Vector3d> omegas() const;
  // Every rank's ended contacts, ordered by end step then pair (the same on every rank).
  const std::vector<dem::CollisionRecord>& collisions() const { return collisions_; }
  // The same, moved out: the device keeps the contacts that end from now on.
  std::vector<dem::CollisionRecord> take_collisions() { return std::exchange(collisions_, {}); }

  // the callback of fix external, at every step (device_steps.cpp)
  void on_step(std::int64_t step, int nlocal, double** f);

 private:
  void start(const std::vector<dem::ParticleInit>& particles);
  void define_contacts();
  std::vector<Eigen::Vector3d> gather(const char* name) const;
  void apply_magnets(long step, int nlocal, double** f);
  void see_pairs(long step);
  void see_pairs_from_list(long step, bool update);
  void see_walls(long step, int nlocal);
  void end_contacts(long step);
  void gather_collisions();

  // The device as dem.device sees it, without particles: its pair coefficients and pair names
  // (a particle-free System: a rank holds no per-particle copy of the bed beside LAMMPS's own
  // share, docs/scaling.md); the placement runs in a System of its own and is dropped.
  dem::System layout_;
  std::vector<int> species_;  // per particle index
  std::unique_ptr<Session> session_;
  MPI_Comm comm_;
  int n_ = 0;
  long steps_ = 0;
  ContactTracker tracker_;
  std::vector<EndedContact> ended_;  // this rank's, not yet gathered
  std::vector<dem::CollisionRecord> collisions_;
  std::vector<int> local_of_;   // particle index -> local or ghost index at this step, or -1
  std::vector<int> local_set_;  // the particle indices set in local_of_ at this step
  bool magnets_ = false;        // a species has a dipole moment
  ContactReading reading_;
  long last_tracked_ = -1;  // the last step whose contacts were read (a run's setup repeats it)
  std::vector<ReplicaCoeffs> replica_;  // per type pair (a * ns + b), for PairList
  dem::ExternalField field_;
};

}  // namespace maic::dem_lammps
