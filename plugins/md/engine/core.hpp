// Lennard-Jones force field, neighbour lists and the NVE integrator (reduced LJ units, mass 1).
//
// Potential (Jones 1924; truncated and energy-shifted, Allen & Tildesley 1987 sec. 5.2.3):
//   phi(r) = 4 [ (1/r)^12 - (1/r)^6 ] - phi(rc)   for r < rc, 0 beyond          [epsilon, r in
//   sigma] force on i from j:  F_ij = 24 [ 2 (1/r)^12 - (1/r)^6 ] / r^2 * (r_i - r_j)
//   [epsilon/sigma]
// The shift changes energies only; the force is discontinuous at rc (docs/modelling-notes.md:
// grazing collisions probe the cutoff).
//
// Neighbour search: the thesis's "chaining mesh + linked list" (sec. 2.3; Hockney & Eastwood,
// Allen & Tildesley sec. 5.3.2), built here by a counting sort of atoms by bin instead of
// linked lists (same bins, contiguous memory). Bins have edge >= (rc + skin)/2 (LAMMPS's
// default binsize), so each atom's neighbours lie within +-2 bins and a half stencil (62 bins
// plus the later atoms of the home bin) finds each pair once. Periodic boxes index the m^3 bins
// directly and scan each 5-bin stencil row as one contiguous range; open boundaries bin by
// HASHING the integer bin coordinates into a table of ~2N buckets (the bin of each atom is
// stored and checked), so atoms that evaporate far away cost nothing: memory and time are O(N)
// whatever the bounding box. A Verlet half list (each pair once, as (i, j) or (j, i) depending
// on the bins; j > i is NOT implied) with skin is kept and rebuilt when any atom has moved more
// than skin/2 since the last build (Verlet 1967; Allen & Tildesley sec. 5.3.1). Periodic cubic
// boxes store the image of each neighbour (27 shifts). The list is stored per atom in atom
// order and does not depend on the number of chunks.
//
// Threads: the atoms are split into T contiguous chunks, one per OpenMP thread; each thread
// builds the list of its chunk, and in the force loop adds F_ij to its own force buffer (both
// i and j). The T buffers are summed in thread order 0..T-1 over the 64-atom blocks that each
// list touches (only those are zeroed and summed), and energies/virials are per-thread partial
// sums added in the same order, so a run is bitwise reproducible for a given thread count.
// Different thread counts differ by round-off only (summation order).
//
// Cross interaction (MDParams::epsilon_12): with split > 0, a pair of atoms on different sides of
// the split (i < split <= j) interacts with epsilon_12 phi(r) (energy and force scaled; sigma and
// the cutoff unchanged), every other pair with phi(r). This is the weaker cross-particle
// attraction eps_12 < eps that lets full LJ nanoparticles bounce head-on (Nietiadi & Urbassek,
// Sci. Rep. 12 (2022) 10486, doi:10.1038/s41598-022-14754-1, and that group's earlier work): the
// particles keep their own cohesion, only the interface between them is weakened. epsilon_12 = 1
// (the default) takes the kernel without the test, bit for bit the plain LJ run.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/cluster_list.hpp"

namespace maic::md {

// The pair-force path (docs/design/md_simd_plan.md; all give the same physics to round-off):
//   atom:    the atom half list below, scalar (any CPU);
//   cluster: the cluster-pair list (cluster_list.hpp) with the portable scalar tile kernel;
//   avx2:    the cluster-pair list with the AVX2 + FMA kernel (x86-64 CPUs with AVX2 and FMA);
//   avx512:  the same list with the AVX-512 kernel (x86-64 CPUs with AVX-512F, AVX2 and FMA);
//   auto:    avx512, else avx2, where the CPU has it, else atom.
// Periodic boxes must be at least 3 (rc + skin) long for every kernel (each searched bin or
// column is then one image of one).
// Results are bit-reproducible for a given kernel and thread count; kernels differ in the
// summation order, so their bits differ (forces agree to ~1e-12 relative).
enum class Kernel { Auto, Atom, Cluster, Avx2, Avx512 };
Kernel parse_kernel(const std::string& name);  // "auto", "atom", "cluster", "avx2", "avx512"
const char* kernel_name(Kernel k);
bool cpu_has_avx2();    // the AVX2 kernels are built and this CPU has AVX2 and FMA
bool cpu_has_avx512();  // the AVX-512 kernels are built and this CPU has AVX-512F, AVX2, FMA

struct Box {
  bool periodic = false;  // false: open (clusters in vacuum); true: periodic cube
  double length = 0.0;    // cube edge [sigma], periodic only
};

struct MDParams {
  double cutoff = 2.5;  // rc [sigma]
  bool shift = true;    // energy-shifted potential
  double skin = 0.3;    // Verlet skin [sigma]
  // Cluster kernels: the search's skin [sigma] (>= skin), the list pruned to rc + skin between
  // searches (cluster_list.hpp, "Dynamic pruning"). Changes the work, not the pairs within rc.
  double outer_skin = 0.9;
  double dt = 0.005;  // time step [tau]
  int threads = 0;    // OpenMP threads, 0 = omp_get_max_threads()
  Box box;
  // Cross interaction (header comment): atoms [0, split) against [split, n) interact with
  // epsilon_12 phi. split = 0 or epsilon_12 = 1: one species, plain LJ.
  int split = 0;
  double epsilon_12 = 1.0;  // [epsilon], >= 0
  Kernel kernel = Kernel::Auto;
};

// The kernel a Simulation with these parameters runs (Auto resolved; throws when the kernel
// asked for cannot run here).
Kernel resolve_kernel(const MDParams& p);

// Pair energy and force/r for the truncated-shifted LJ potential (reduced units).
struct LJ {
  double rc = 2.5, rc2 = 6.25, eshift = 0.0;
  explicit LJ(double cutoff = 2.5, bool shift = true);
  // phi(r) [epsilon] (0 beyond rc)
  double energy(double r) const;
  // -dphi/dr [epsilon/sigma] (0 beyond rc)
  double force(double r) const;
};

// Half neighbour list split in per-thread chunks (see the header comment).
class NeighborList {
 public:
  struct Chunk {
    int i0 = 0, i1 = 0;
    std::vector<int> start;          // size (i1 - i0) + 1, offsets into nbr
    std::vector<std::uint32_t> nbr;  // j | (image << 26)
  };
  static constexpr int kImageShift = 26;
  static constexpr std::uint32_t kIndexMask = (1u << kImageShift) - 1u;

  // Builds all pairs closer than rlist, each once. pos is flat xyz (size 3n). For periodic boxes
  // the positions must lie in [0, L) (Simulation wraps them at each rebuild).
  void build(const double* pos, int n, const Box& box, double rlist, int nchunks);
  const std::vector<Chunk>& chunks() const { return chunks_; }
  // image shift vector for code s (periodic: multiples of L; open: all zero)
  const double* shift(int s) const { return &shifts_[3 * s]; }
  std::size_t pair_count() const;

 private:
  std::vector<Chunk> chunks_;
  std::array<double, 81> shifts_{};
  std::vector<std::uint64_t> key_;  // cell key of each atom
  std::vector<int> bucket_start_, sorted_;
  std::vector<std::uint64_t> sorted_key_;
  std::vector<double> sorted_pos_;
  struct Scratch {  // per-chunk lists in bin order, before the CSR layout in atom order
    std::vector<std::uint32_t> nbr;
    std::vector<int> at, off;
  };
  std::vector<Scratch> scratch_;
  struct Builder;  // build()'s steps and the state they share (neighbor_list.cpp)
};

struct EnergyTerms {
  double potential = 0.0;  // [epsilon]
  double virial = 0.0;     // W = sum_pairs r_ij . F_ij [epsilon]
};

// NVE molecular dynamics of identical atoms (mass 1) with velocity Verlet
// (Swope, Andersen, Berens & Wilson 1982):
//   v(t+dt/2) = v(t) + dt/2 F(t);  x(t+dt) = x(t) + dt v(t+dt/2);  v(t+dt) = v(t+dt/2) + dt/2
//   F(t+dt)
class Simulation {
 public:
  Simulation(std::vector<double> pos, std::vector<double> vel, const MDParams& p);

  int size() const { return n_; }
  int threads() const { return nthreads_; }
  const MDParams& params() const { return p_; }
  const LJ& lj() const { return lj_; }

  // Velocity Verlet steps at params().dt (or at a given dt, used by FIRE).
  void run(long nsteps);
  void step(double dt);

  // Forces for the current positions (also recomputed by each step). The energy and virial are
  // computed with them on the atom path, and on the cluster paths when first asked for (one
  // extra pass with the energy kernel; a step's force pass skips them).
  void compute_forces();
  double potential_energy() const { return terms().potential; }
  double virial() const { return terms().virial; }
  double kinetic_energy() const;  // sum v^2/2 [epsilon]
  // Pressure of a periodic box: P = (2 KE + W) / (3 V) [epsilon/sigma^3]
  double pressure() const;

  std::vector<double>& positions() { return pos_; }
  std::vector<double>& velocities() { return vel_; }
  const std::vector<double>& positions() const { return pos_; }
  const std::vector<double>& velocities() const { return vel_; }
  const std::vector<double>& forces() const { return force_; }
  // After changing positions from outside: forces and list are recomputed.
  void positions_changed();

  Kernel kernel() const { return kernel_; }
  // Calls fn(i, j, shift) for every listed pair (each once; the list holds every pair within
  // rc, and more): d = x_i - x_j - shift is its separation [sigma].
  template <class Fn>
  void for_each_pair(Fn&& fn) const;
  // Atom pairs the force kernel evaluates per step: listed pairs (atom), 16 per tile (cluster).
  std::size_t pairs_evaluated() const;
  long list_builds() const { return builds_; }
  long list_prunes() const { return prunes_; }  // cluster kernels: prunes between searches
  long steps_done() const { return steps_; }

 private:
  void rebuild_list();
  void prune_list();
  int kick_drift(double h, double dt, bool close_kick);
  void advance(double dt, bool close_kick);
  void closing_kick(double h);
  double outer_skin() const;
  bool cross() const;  // a cross interaction epsilon_12 != 1 is in effect
  template <bool Periodic, bool Cross>
  void force_kernel();
  void cluster_pass(bool energy, bool store_forces, const double* gather_pos = nullptr) const;
  ClusterKernel prepare_pass(bool energy) const;
  void cluster_pass_part(int t, ClusterKernel kern, bool store_forces,
                         const double* gather_pos) const;
  const EnergyTerms& terms() const;
  // Cluster paths (core_slots.cpp): inside run() and step() the state lives in the clusters'
  // slot order, packed as the coordinates, and each thread moves, gathers and reduces only the
  // clusters of its work range; the atom-order arrays are written back when the call returns
  // and at each search.
  void enter_slots();
  void leave_slots() const;
  void reset_slot_state();
  void kick_drift_part(int t, double h, double dt, bool close_kick, double& mb, double& mp);
  int kick_drift_forces_slots(double h, double dt, bool close_kick);
  long run_slots(long first, long nsteps);
  void closing_kick_slots(double h);

  MDParams p_;
  LJ lj_;
  int n_ = 0, nthreads_ = 1;
  std::vector<double> pos_, vel_, force_, pos_at_build_;  // pos_at_build_: atom kernel
  std::vector<std::vector<double>> buffers_;              // per-thread force buffers (T > 1)
  static constexpr int kBlock = 64;                       // atoms per block of the force reduction
  std::vector<std::vector<char>> touched_;  // per thread: blocks its list writes to (T > 1)
  mutable std::vector<EnergyTerms> partial_;
  mutable EnergyTerms terms_;
  mutable bool terms_valid_ = false;
  Kernel kernel_ = Kernel::Atom;
  NeighborList list_;                         // atom kernel
  ClusterList clusters_;                      // cluster kernels
  mutable std::vector<AlignedDoubles> cbuf_;  // per thread: packed cluster forces
  // Slot-order state (cluster paths): velocities [sigma/tau], forces [epsilon/sigma], and the
  // positions at the last search and prune [sigma], 12 doubles a cluster; the positions are the
  // list's packed coordinates.
  mutable AlignedDoubles vq_, fq_;
  AlignedDoubles xbq_, xpq_;
  bool in_slots_ = false;     // inside run()/step(): the slot arrays hold the state
  struct alignas(64) Moved {  // a thread's largest squared displacements [sigma^2], a line each
    double b = 0.0, p = 0.0;  // since the search, since the prune
  };
  std::vector<Moved> moved_;
  long builds_ = 0, prunes_ = 0, steps_ = 0;
  bool list_valid_ = false;
};

template <class Fn>
void Simulation::for_each_pair(Fn&& fn) const {
  if (kernel_ != Kernel::Atom) return clusters_.for_each_pair(fn);
  for (const auto& c : list_.chunks())
    for (int i = c.i0; i < c.i1; ++i)
      for (int k = c.start[i - c.i0]; k < c.start[i - c.i0 + 1]; ++k) {
        const std::uint32_t code = c.nbr[k];
        fn(i, static_cast<int>(code & NeighborList::kIndexMask),
           list_.shift(static_cast<int>(code >> NeighborList::kImageShift)));
      }
}

}  // namespace maic::md
