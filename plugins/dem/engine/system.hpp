// DEM system: spheres of several species in a closed box, contacts (Walton–Braun + Walton
// friction, or Hertz–Mindlin), van der Waals, magnetic point dipoles, velocity Verlet with
// quaternions, cell-list neighbour search, collision log, diagnostics, checkpoint/restart.
//
// Time integration (velocity Verlet; Verlet 1967, as in LIGGGHTS/LAMMPS nve/sphere):
//   v += dt/2 F/m,  w += dt/2 tau/J,  x += dt v,  q <- exp(dt w/2) q   (space-frame w)
//   forces at x(t+dt) with the half-step velocities, then v += dt/2 F/m, w += dt/2 tau/J.
//   Spheres: J = (2/5) m R^2 (isotropic, so the space-frame w needs no gyroscopic term). The
//   dipole is fixed in the body: m(t) = R(q) m_body.
//
// Neighbours: a half Verlet list (pairs i < j with |r_ij| < R_i + R_j + vdw_cutoff + skin), held
// as structure-of-arrays (index arrays apart from the contact histories), found by the two-level
// hashed cell search of neighbour_search.hpp (small spheres in cells sized for them, the big ones
// in a coarse grid: the 2.36 mm : 200 um mixture is not binned at the magnets' size), rebuilt when
// a particle has moved more than skin/2. Contact histories are carried over at a rebuild by
// merging the old and new sorted lists. Wall history: 6 slots per particle, plus a bit mask of
// the active ones so that particles away from the walls skip them.
//
// Threads (OpenMP): run(n) is one parallel region for all n steps. Pair forces are computed per
// pair (each pair owns its history and output slot), then each particle sums its pairs in a fixed
// order (own pairs by index, then pairs where it is second). Magnet–magnet forces: all pairs
// among the magnets, each pair once into its own slot, summed per magnet in a fixed order
// (dipole_pairs.hpp; O(M^2), intended for M up to a few hundred). The result is BITWISE
// identical for any thread count, and for any skin.
//
// The implementation, by topic: system.cpp (construction, per-particle properties),
// system_insertion.cpp, system_neighbours.cpp (list and history carry-over), system_pairs.cpp
// and system_pair_forces.hpp (pair forces and their thread split), system_walls.hpp,
// system_integration.cpp (advance; the force loops compiled once per normal model),
// collision_log.cpp, system_queries.cpp (energies, contacts, diagnostics), system_checkpoint.cpp;
// the state's structures are in system_state.hpp.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <iosfwd>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/contact.hpp"
#include "engine/dipole_pairs.hpp"
#include "engine/magnetics.hpp"
#include "engine/neighbour_search.hpp"
#include "engine/params.hpp"
#include "engine/spin_barrier.hpp"
#include "engine/system_state.hpp"

namespace maic::dem {

struct DiagnosticSample {
  double t = 0.0;
  std::vector<std::vector<double>> number_density;  // [species][cell], fraction of the species
  std::vector<double> mean_speed;                   // [species] mean |v| [m/s]
  std::vector<double> mean_omega;                   // [species] mean |w| [rad/s]
};

class System {
 public:
  explicit System(Params p);  // validates the time step (throws std::invalid_argument)

  // Random sequential addition (seeded; 2 % clearance), species in order of decreasing radius.
  // counts[s] particles of species s. Throws std::runtime_error when the solid fraction exceeds
  // phi_limit or a particle cannot be placed in max_attempts tries.
  void insert_random(const std::vector<int>& counts, std::uint64_t seed, double phi_limit = 0.3,
                     long max_attempts = 1000000);
  void insert(const std::vector<ParticleInit>& particles);  // explicit placement

  void step();
  void run(long nsteps);

  // --- state ---
  int size() const { return static_cast<int>(particles_.position.size()); }
  double time() const { return time_; }
  long steps() const { return steps_; }
  const Params& params() const { return params_; }
  int species_of(int i) const { return particles_.species[i]; }
  const Eigen::Vector3d& position(int i) const { return particles_.position[i]; }
  const Eigen::Vector3d& velocity(int i) const { return particles_.velocity[i]; }
  const Eigen::Vector3d& omega(int i) const { return particles_.omega[i]; }
  const Eigen::Quaterniond& orientation(int i) const { return particles_.orientation[i]; }
  const Eigen::Vector3d& force(int i) const { return particles_.force[i]; }
  const Eigen::Vector3d& torque(int i) const { return particles_.torque[i]; }
  Eigen::Vector3d dipole(int i) const {  // space frame [A m^2]
    return particles_.orientation[i] * particles_.body_dipole[i];
  }
  double mass(int i) const { return properties_.mass[i]; }
  double inertia(int i) const { return properties_.inertia[i]; }
  double radius(int i) const { return properties_.radius[i]; }
  void set_velocity(int i, const Eigen::Vector3d& v) { particles_.velocity[i] = v; }
  void set_omega(int i, const Eigen::Vector3d& w) { particles_.omega[i] = w; }

  // --- energies [J] ---
  double kinetic_energy() const;  // translational
  double rotational_energy() const;
  double gravity_energy() const;  // -m g.x
  double contact_energy() const;  // elastic energy of normal springs (pairs and walls)

  // --- contacts ---
  std::vector<std::pair<int, int>> contact_pairs() const;  // overlapping pairs from the list
  std::vector<std::pair<int, int>> contact_pairs_brute_force() const;
  double max_friction_ratio() const { return max_friction_ratio_; }  // max |F_t|/(mu F_N) so far
  long neighbour_builds() const { return neighbour_builds_; }
  // times the pair kernel's lists were pruned (system_state.hpp's PrunedPairs; 0 for a dilute
  // list, Walton–Braun, or Params::scalar_pairs)
  long pair_prunes() const { return pair_prunes_; }
  // Splits of the particles among the threads (at every neighbour build, and where the measured
  // times were unbalanced: Params::balance_interval)
  long thread_splits() const { return thread_splits_; }
  std::size_t neighbour_pairs() const { return pairs_.i.size(); }

  // --- collision log ---
  const std::vector<CollisionRecord>& collisions() const { return collisions_; }
  // The log so far, moved out: the System keeps the collisions that end from now on (a log
  // streamed to a file as the run goes holds only those of one stretch in memory).
  std::vector<CollisionRecord> take_collisions() { return std::exchange(collisions_, {}); }
  std::map<std::string, long> collision_counts(double t0, double t1) const;  // t_start in [t0,t1)

  // --- diagnostics ---
  std::vector<std::vector<double>> number_density(int ncells = 5) const;  // horizontal (z) cells
  std::vector<double> mean_speed() const;
  std::vector<double> mean_omega() const;

  // --- the state of another integrator (dem_lammps: the same device stepped by LAMMPS) ---
  // Takes positions, velocities and angular velocities [SI] of every particle, the time and
  // step count, and appends the contacts that ended since the last call, so that the
  // diagnostics and the plugin's tables read that state. The contact histories are not the
  // other integrator's, so such a System refuses to step afterwards (std::logic_error).
  void adopt_state(const std::vector<Eigen::Vector3d>& x, const std::vector<Eigen::Vector3d>& v,
                   const std::vector<Eigen::Vector3d>& w, double t, long steps,
                   const std::vector<CollisionRecord>& ended);

  // --- checkpoint / restart (binary; restart needs a System built from the same Params) ---
  void save(std::ostream& os) const;
  void load(std::istream& is);

  // magnet-magnet pair evaluations a step (all pairs, or the cutoff list's length)
  std::size_t dipole_pairs() const { return dipoles_.pairs(); }
  // The largest stable time step, t_c / dt_safety of the pair with the shortest collision
  // time t_c (Hertz-Mindlin: at v_ref) [s]; the static form builds the pair table of p alone.
  double max_time_step() const;
  static double max_time_step(Params p);
  const PairCoeffs& pair_coeffs(int si, int sj) const {  // sj = -1: wall
    if (sj >= 0 && sj < si) std::swap(si, sj);
    return coeff_table_[static_cast<std::size_t>(coeff_index(si, sj))];
  }
  std::string pair_type(int si, int sj) const;

 private:
  using StepConstants = detail::StepConstants;
  using EndedContact = detail::EndedContact;

  // --- construction (system.cpp) ---
  void build_coeff_table();
  void check_time_step() const;
  void add_particle(int s, const Eigen::Vector3d& x, const Eigen::Vector3d& v,
                    const Eigen::Vector3d& w, const Eigen::Quaterniond& q,
                    const Eigen::Vector3d& mb);
  void derive_per_particle();  // properties_ and the wall masks from the state
  void derive_particle(std::size_t i);
  int coeff_index(int si, int sj) const {
    return si * (species_count_ + 1) + (sj < 0 ? species_count_ : sj);
  }

  // --- neighbour list (system_neighbours.cpp) ---
  void build_neighbours();
  bool moved_since_build() const;  // a particle moved more than skin/2, or the list is stale

  // --- pair forces (system_pair_forces.hpp, per normal model M) and their thread split
  // (system_pairs.cpp) ---
  // whether pair k can exert a force this step: within contact or vdW reach, or with a contact
  // history still open (system_pair_forces.hpp)
  bool pair_in_reach(int k) const;
  bool pair_near(int k) const;  // its distance test alone (pair_in_reach without the history)
  detail::ReachTest reach_test() const;  // pair_near's test on views of the arrays
  // one pair's force, for a pair in reach
  template <class M>
  void pair_force(int k, long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                  Eigen::Vector3d& fo, Eigen::Vector3d& to);
  // pair forces summed into pair_sums_ (orphaned: called by every thread of advance's region)
  template <class M>
  void pair_forces(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                   std::size_t tid);
  template <class M>  // pair_forces' part after the cross terms: the thread's own pairs
  void own_pairs(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                 std::size_t tid);
  // own_pairs of Hertz–Mindlin, its contacts four at a time (pair_kernel.hpp)
  template <class M>
  void cross_pair_forces(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                         std::size_t tid);
  void own_pairs_lanes(long stepno, double t, std::vector<EndedContact>& ended, double& ratio,
                       std::size_t tid);
  // own_pairs_lanes' parts: the pruned list (prune_pairs when moved_since_prune or stale), and
  // its chunks
  bool moved_since_prune(std::size_t tid) const;
  bool prune_is_stale(std::size_t tid) const;
  void prune_pairs(std::size_t tid);
  int scan_chunk(detail::PairChunk& ch, const int* list, int p, int pend, int i1) const;
  template <bool kTouch>
  void sum_chunk(detail::PairChunk& ch, const detail::PairContacts& views, long stepno, double t,
                 std::vector<EndedContact>& ended, double& ratio, const detail::CrossPair*& cross);
  template <bool kTouch>
  void add_cross_pair(detail::PairSums::View& sums, const detail::CrossPair& c);
  void partition_pairs(int nth);
  void estimate_costs();             // schedule_.cost from the last step's contacts
  void update_slowness(int nth);     // schedule_.slowness from the times since the split
  bool split_unbalanced() const;     // a thread's time exceeds the mean (Params::balance_*)
  void assign_cross_pairs(int nth);  // cross pairs and their slots for the new ranges

  // --- walls (system_walls.hpp, per normal model M) ---
  bool near_walls(const StepConstants& c, int i) const;  // in contact with or in reach of a wall
  template <class M>
  void wall_forces(const StepConstants& c, int i, long stepno, double t,
                   std::vector<EndedContact>& ended, double& ratio, Eigen::Vector3d& F,
                   Eigen::Vector3d& T);
  // i rests on the floor alone, its contact open (floor_kernel.hpp's case); alpha: the overlap
  bool on_floor_only(const StepConstants& c, int i, double& alpha) const;
  template <class M>  // wall_forces of a particle near the walls
  void wall_contacts(const StepConstants& c, int i, long stepno, double t,
                     std::vector<EndedContact>& ended, double& ratio, Eigen::Vector3d& F,
                     Eigen::Vector3d& T);

  // --- integration (system_integration.cpp; the step loop per normal model M) ---
  void advance(long nsteps);  // nsteps velocity-Verlet steps in one OpenMP region
  StepConstants step_constants() const;
  // per-thread scratch, pair sums, magnets' moments, the run's copy of the particles' state
  void prepare_run(const StepConstants& c);
  void store_run_state();  // run_ back into particles_
  template <class M>
  void step_loop(const StepConstants& c, long nsteps, bool init, int team, std::size_t tid,
                 long& done);   // one thread's part of advance
  void first_forces(int team);  // the list and split before the first force evaluation
  template <class M>
  void force_phase(const StepConstants& c, long stepno, double t, bool kick, bool fuse,
                   std::size_t tid);
  template <class M>
  void finish_particle(const StepConstants& c, int i, long stepno, double t,
                       const Eigen::Vector3d& B_uniform, bool kick, std::size_t tid,
                       std::vector<EndedContact>& ended, double& ratio);
  void drift(const StepConstants& c, int i, std::size_t tid);
  // finish_particle and drift of the non-magnets [b, e): walls per particle, the rest vectorised
  // (particle_kernel.hpp)
  template <class M>
  void finish_plain(const StepConstants& c, int b, int e, long stepno, double t, std::size_t tid,
                    std::vector<EndedContact>& ended, double& ratio);
  bool plain_path(const StepConstants& c) const;  // finish_plain can take the particle loop
  void prefetch_wall(int i) const;                // i's wall contact of the last step
  void store_plain_forces(const StepConstants& c, std::size_t tid);  // F, tau finish_plain left
  bool any_moved(const StepConstants& c) const;
  int first_nonfinite(const StepConstants& c) const;
  void finish_run(const StepConstants& c, long done);  // time, merged logs, finiteness check

  // --- collision log (collision_log.cpp) ---
  // closes the record of a contact of i with j (j = -1: wall `wall`) that ended at stepno
  void end_contact(std::vector<EndedContact>& ended, long stepno, double t, int i, int j, int wall,
                   const ContactLog& lg, double vn_end, const PairCoeffs& c) const;
  void merge_ended_contacts(std::size_t threads);  // into collisions_, in a fixed order

  // configuration
  Params params_;
  int species_count_ = 0;
  ExternalField field_;
  std::vector<PairCoeffs> coeff_table_;  // (ns + 1) x ns layout via coeff_index
  double vdw_range_ = 0.0;               // vdW range beyond contact [m]

  // state
  double time_ = 0.0;
  long steps_ = 0;
  bool adopted_ = false;                     // adopt_state() was called: no more steps
  bool forces_valid_ = false;                // particles_.force and torque are those of now
  detail::ParticleState particles_;          // checkpointed
  detail::ParticleProperties properties_;    // derived from the species
  detail::WallContacts walls_;               // wall contact histories
  detail::PairList pairs_;                   // neighbour pairs and their contact histories
  std::vector<CollisionRecord> collisions_;  // the collision log
  long neighbour_builds_ = 0;
  long pair_prunes_ = 0;
  long thread_splits_ = 0;
  double max_friction_ratio_ = 0.0;

  // machinery of the step (not state: rebuilt as needed)
  NeighbourSearch search_;
  detail::PairList next_pairs_;    // the list being built (build_neighbours' scratch)
  detail::PairSchedule schedule_;  // the threads' ranges and cross pairs
  detail::PairSums pair_sums_;     // per particle, written by pair_forces
  detail::RunState run_;           // the particles' state during advance (particles_ between)
  detail::ThreadScratch scratch_;  // per thread results of a run
  detail::PrunedPairs pruned_;     // the pair kernel's pruned lists
  DipolePairs dipoles_;            // magnet–magnet pairs
  SpinBarrier barrier_;            // the per-step barriers of advance (spin_barrier.hpp)
};

}  // namespace maic::dem
