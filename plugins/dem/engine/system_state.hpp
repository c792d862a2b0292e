// The state a System holds, grouped by purpose: the particles' dynamic state (checkpointed) and
// the values derived from their species, the wall and pair contacts with their histories, the
// threads' split of the pair list, and the per-thread scratch of a run. Private to System: plain
// structures of arrays, so that the force loops index the arrays directly.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/contact.hpp"
#include "engine/floor_kernel.hpp"
#include "engine/pair_kernel.hpp"
#include "engine/params.hpp"
#include "engine/soa.hpp"

namespace maic::dem::detail {

// The kernels' view of a structure-of-arrays copy (particle_kernel.hpp's Lanes3).
inline Lanes3 lanes(Soa3& v) {
  return {v.x.data(), v.y.data(), v.z.data()};
}

// Dynamic state of every particle, indexed by particle (checkpointed).
struct ParticleState {
  std::vector<Eigen::Vector3d> position;     // x [m]
  std::vector<Eigen::Vector3d> velocity;     // v [m/s]
  std::vector<Eigen::Vector3d> omega;        // space-frame angular velocity w [rad/s]
  std::vector<Eigen::Vector3d> force;        // F of the last force evaluation [N]
  std::vector<Eigen::Vector3d> torque;       // tau of the last force evaluation [N m]
  std::vector<Eigen::Vector3d> body_dipole;  // magnetic moment in the body frame [A m^2]
  // positions at the last neighbour build (empty: the list is stale)
  std::vector<Eigen::Vector3d> position_at_build;
  std::vector<Eigen::Quaterniond> orientation;  // q: body frame to space frame
  std::vector<int> species;                     // species index
};

// Per particle values that follow from the species (derived again after a load).
struct ParticleProperties {
  std::vector<double> mass, inertia, radius;  // [kg], [kg m^2], [m]
  std::vector<double> inv_mass, inv_inertia;  // their inverses, for the kicks
  std::vector<int> magnets;                   // particle index of each magnet
  std::vector<int> magnet_index;              // magnet number of each particle, -1 if none
};

// Contacts with the six box walls: slot 6 i + w for particle i and wall w (x-, x+, y-, y+, z-,
// z+).
struct WallContacts {
  std::vector<ContactHistory> history;  // per slot (checkpointed)
  std::vector<ContactLog> log;          // per slot, collision-log accumulators (checkpointed)
  // per particle, bit w = history[6 i + w].active, so that particles away from the walls skip
  // them (derived)
  std::vector<std::uint8_t> active_mask;
};

// The half Verlet list as structure of arrays: pairs (i[k], j[k]) sorted by (i, j), i < j.
// Checkpointed, so that a restart continues the contacts.
struct PairList {
  std::vector<std::int32_t> i, j;       // the pair's particles
  std::vector<ContactHistory> history;  // per pair
  std::vector<ContactLog> log;          // per pair, collision-log accumulators
  std::vector<int> own_begin;  // pairs with first particle i: [own_begin[i], own_begin[i + 1])
  // per pair, history[k].active (derived): the range test of every listed pair at every step
  // reads these bytes, not the 56-byte histories (a dense bed's list of histories is ~10 MB, and
  // streaming it bound the pair loop by memory bandwidth)
  std::vector<std::uint8_t> open;

  void derive_open() {
    open.resize(history.size());
    for (std::size_t k = 0; k < history.size(); ++k) open[k] = history[k].active != 0;
  }
};

// The range test of a neighbour pair (System::pair_near) on views of the arrays, so that a pair
// loop holds the pointers in registers.
struct ReachTest {
  const std::int32_t *i, *j;  // PairList::i, j
  const double *x, *y, *z;    // positions [m]
  const double* radius;       // [m]
  double extra;               // vdW range beyond contact [m]

  [[gnu::always_inline]] bool near(int k) const {
    const int a = i[k], b = j[k];
    const double dx = x[b] - x[a], dy = y[b] - y[a], dz = z[b] - z[a];
    const double r2 = (dx * dx + dy * dy) + dz * dz;  // Eigen's squaredNorm order
    const double rc = radius[a] + radius[b] + extra;
    return r2 < rc * rc;
  }
};

// Per particle sums of the pair forces of one step (System::pair_forces).
struct PairSums {
  Soa3 force;       // pair forces on the particle [N]
  Soa3 tangential;  // sum of n x F_t over its pairs [N]; tau = R times it
  // 0: both sums are zero this step and not written (touch writes the zeros)
  std::vector<std::uint8_t> touched;
  // 1: near a wall, its forces added, and `tangential` holds the whole torque (finish_plain)
  std::vector<std::uint8_t> walled;

  void touch(int i) {
    if (touched[i]) return;
    force.set(i, Eigen::Vector3d::Zero());
    tangential.set(i, Eigen::Vector3d::Zero());
    touched[i] = 1;
  }
  Eigen::Vector3d force_sum(int i) const { return touched[i] ? force[i] : Eigen::Vector3d::Zero(); }
  struct View;
  View view();
  Eigen::Vector3d tangential_sum(int i) const {
    return touched[i] ? tangential[i] : Eigen::Vector3d::Zero();
  }
};

// PairSums' arrays as pointers, for the pair loops (a store to `touched`, a byte, may alias
// anything: through a view the loop keeps its pointers in registers).
struct PairSums::View {
  std::uint8_t* touched;
  double *fx, *fy, *fz, *tx, *ty, *tz;

  [[gnu::always_inline]] void touch(int i) {
    if (touched[i]) return;
    fx[i] = fy[i] = fz[i] = tx[i] = ty[i] = tz[i] = 0.0;
    touched[i] = 1;
  }
  // f into i's force, t into its n x F_t (Eigen's +=: one add per component)
  [[gnu::always_inline]] void add(int i, const Eigen::Vector3d& f, const Eigen::Vector3d& t) {
    fx[i] += f.x();
    fy[i] += f.y();
    fz[i] += f.z();
    tx[i] += t.x();
    ty[i] += t.y();
    tz[i] += t.z();
  }
  // -f into j's force, t into its n x F_t
  [[gnu::always_inline]] void add_reaction(int j, const Eigen::Vector3d& f,
                                           const Eigen::Vector3d& t) {
    fx[j] -= f.x();
    fy[j] -= f.y();
    fz[j] -= f.z();
    tx[j] += t.x();
    ty[j] += t.y();
    tz[j] += t.z();
  }
};
inline PairSums::View PairSums::view() {
  return {touched.data(),      force.x.data(),      force.y.data(),     force.z.data(),
          tangential.x.data(), tangential.y.data(), tangential.z.data()};
}

// A pair whose second particle belongs to a later thread's range (System::pair_forces).
struct CrossPair {
  int k;     // pair index
  int slot;  // its output slot; the slots are ordered by (j, k)
};

// The split of the particles and their pairs among the threads, remade with the neighbour list.
struct PairSchedule {
  int threads = 0;  // thread count the split was made for (0: stale)
  // thread t owns the particles [range_begin[t], range_begin[t + 1]) and their own pairs
  std::vector<int> range_begin;
  // per thread: the estimated cost of its range at the split (estimate_costs' units)
  std::vector<double> range_cost;
  // per thread: its measured time per unit of estimated cost, relative (mean 1), carried from
  // split to split (a slower core, or a range the estimate undervalues, gets less)
  std::vector<double> slowness;
  std::vector<std::vector<CrossPair>> cross_pairs;  // per thread, k ascending
  // particle j's cross-pair slots: [cross_begin[j], cross_begin[j + 1]), ordered by pair
  std::vector<int> cross_begin;
  std::vector<Eigen::Vector3d> cross_force;       // per slot: the force on i [N]
  std::vector<Eigen::Vector3d> cross_tangential;  // per slot: n x F_t [N]
  std::vector<std::uint8_t> cross_on;             // per slot: 1 if the pair acts this step
  std::vector<double> cost;                       // scratch: cumulative cost per particle
  std::vector<int> fill;                          // scratch: next free slot per particle
};

// A contact that ended, sorted by step, then by key = i (n + 6) + (j, or n + wall).
struct EndedContact {
  long step;
  std::uint64_t key;
  CollisionRecord record;
};

// A thread's next own pairs for pair_kernel.hpp (System::own_pairs_lanes): those in reach, and
// the order in which their results and the cross pairs' are summed. Two per thread: one is
// evaluated while the next one's histories arrive.
// Written at every chunk, so one thread's chunks share no cache line with another's: the struct
// is aligned, and each array has a cache line unused at its end (the heap places the two
// threads' arrays side by side).
struct alignas(64) PairChunk {
  static constexpr int kSize = 64;  // entries: their histories stay in the L1 cache
  static constexpr int kPad = 64;   // bytes never written after each array
  int n = 0, m = 0;                 // entries in pairs, in order
  std::vector<int> pairs;           // the pairs in reach, k ascending
  // in k order, per pair that acts: its entry in `pairs`, or -1 for the thread's next cross pair
  std::vector<int> order;
  Soa3 force, tangential;            // per entry of `pairs`: pair_force's fo, to
  std::vector<std::uint8_t> scalar;  // per entry: 1 if pair_force computes it

  PairChunk()
      : pairs(kSize + kPad / sizeof(int)), order(kSize + kPad / sizeof(int)), scalar(kSize + kPad) {
    force.resize(kSize + kPad / sizeof(double));
    tangential.resize(kSize + kPad / sizeof(double));
  }
};

// The pair kernel's pruned lists (System::own_pairs_lanes), in the manner of GROMACS's dynamic
// pruning (since GROMACS 2018: an outer list and an inner one within rlistInner, re-pruned at an
// interval; src/gromacs/nbnxm/pairlistparams.h; ours re-prunes on a displacement instead): per
// thread, its own pairs of the neighbour list that are within reach plus a buffer, those with an
// open contact, and its cross pairs. Valid while no particle has moved kRedo buffers since the
// prune: a pair left out was at least reach + buffer apart and had no contact, so it cannot have
// come within reach (kRedo < 1/2 leaves room for the rounding of the distances). Derived, never
// checkpointed: made again after every neighbour build, thread split and run start.
struct PrunedPairs {
  static constexpr double kRedo = 0.45;
  long generation = 0;  // bumped when the lists must be made again
  // prune at all: a dilute list (under 2 pairs a particle) is kept whole, as its pruning would
  // cost the displacement test of every particle at every step for little (the settled 1050
  // bed: 6 % slower)
  bool on = false;
  double buffer = 0.0;                  // [m]
  std::vector<long> made;               // per thread: the generation its list was made in
  std::vector<std::vector<int>> inner;  // per thread: pair indices, ascending
  Soa3 position;                        // the positions at the prune [m]
  struct alignas(64) Flag {             // one cache line each: written by one thread a step
    int moved = 0;                      // a particle of the thread moved kRedo buffers
  };
  std::vector<Flag> moved;
};

// Time a thread spent on its own range (one cache line each) [s].
struct alignas(64) ThreadBusy {
  double start = 0.0;  // when the current step's work began
  double busy = 0.0;   // summed since the last split
  long steps = 0;      // steps summed in busy
};

// Per thread results of one run, written by that thread and read by all after a barrier (the
// flags) or once after the run (the rest).
struct ThreadScratch {
  std::vector<std::vector<EndedContact>> ended;  // contacts that ended, merged after the run
  std::vector<std::vector<int>> near;            // scratch: the particles near a wall
  std::vector<std::vector<FloorEntry>> floor;    // scratch: those resting on the floor alone
  std::vector<PairChunk> chunks;                 // scratch: pairs for pair_kernel.hpp

  std::vector<double> friction_ratio;  // largest |F_t| / (mu F_N)
  std::vector<int> first_nonfinite;    // first particle with a non-finite state (n: none)
  std::vector<int> moved;              // 1: a particle moved more than skin/2 (rebuild)
  std::vector<ThreadBusy> busy;        // per thread, for the timing-corrected split
};

// Values fixed for one call of System::advance, read by every particle at every step.
struct StepConstants {
  int n;                     // particles
  std::size_t threads;       // thread count asked for (the per-thread arrays' size)
  long first_step;           // steps done before this run
  double dt, half_dt;        // [s]
  double rebuild_distance2;  // (skin/2)^2: a particle moved further forces a rebuild [m^2]
  bool vdw;                  // van der Waals on
  double vdw_cutoff;         // [m]
  double vdw_min_sep;        // [m]
  double hamaker;            // [J]
  bool collision_log;        // log the contacts
  Eigen::Vector3d box_lo;    // [m]
  Eigen::Vector3d box_hi;    // [m]
  Eigen::Vector3d gravity;   // [m/s^2]
  int magnets;               // magnet count
  bool dipole_pairs;         // magnet-magnet forces (dipole_dipole with two magnets or more)
  bool field_on;             // an external field
  bool field_uniform;        // ... that is uniform (no gradient force; B once a step)
  bool rotate_all;           // integrate every orientation, not only the magnets'
  // floor contacts four at a time (floor_kernel.hpp): Walton–Braun with gamma = 1/3, no vdW
  bool floor_lanes;
};

}  // namespace maic::dem::detail
