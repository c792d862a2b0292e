// Cluster-pair neighbour list for the SIMD force kernels (issue 18; GROMACS's "nbnxm" scheme,
// Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641, and the GROMACS reference manual, "Pair
// lists generation"; our own implementation, design in docs/design/md_simd_plan.md).
//
// The atoms are sorted spatially: the x-y plane is cut into columns of edge a ~ (4/rho)^(1/3)
// (so a column holds about 4 atoms per a of height), each column is sorted on z (ties by atom
// id: a total order, so the sort is deterministic) and cut into clusters of 4 consecutive atoms.
// A column's last cluster is padded with fillers: slots with no atom, parked at distinct points
// far from everything (they never come within the cutoff of anything, so a mask drops them).
// Open boxes hash the columns (sorted keys), so atoms that evaporate far away cost nothing.
//
// The list is a half list of cluster pairs ("tiles"): for each i-cluster and image shift S, the
// j-clusters cj whose bounding box lies within rlist of ci's and that have at least one atom
// pair closer than rlist; each atom pair appears once (cj > ci, or cj == ci with a shift index
// above the zero shift; the self tile cj == ci, S = 0 keeps the pairs p < q only). The kernel
// computes all 16 pairs of a tile with SIMD and masks those beyond the cutoff, so the list is as
// exact as the atom list: with rebuilds when an atom has moved by skin/2, every pair within rc
// is in a tile.
//
// Dynamic pruning (GROMACS's scheme, manual "Pair list buffering"): the search above runs at an
// outer radius rc + outer skin and is repeated only when an atom has moved by half that skin;
// in between, prune() keeps the outer tiles that have an atom pair within the inner radius
// rc + skin (with the current positions), repeated when an atom has moved by half the inner
// skin since. A pair within rc is then always in an inner tile, so the kernels see every
// interacting pair while evaluating fewer tiles, and the costly search runs less often.
//
// Layout: cluster c owns slots 4c..4c+3; its coordinates are stored packed as
// x0 x1 x2 x3 y0 .. y3 z0 .. z3 (12 doubles, 96 bytes) so the kernel loads a j-cluster's x, y
// and z as one 4-wide vector each, and its forces are stored the same way.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <new>
#include <utility>
#include <vector>

#include "engine/cluster_kernel.hpp"

namespace maic::md {

struct Box;

// 64-byte aligned storage for the packed cluster arrays (the kernel's 32-byte loads never
// straddle a cache line).
template <class T>
struct AlignedAllocator {
  using value_type = T;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) {}
  T* allocate(std::size_t n) {
    return static_cast<T*>(::operator new(n * sizeof(T), std::align_val_t(64)));
  }
  void deallocate(T* p, std::size_t) { ::operator delete(p, std::align_val_t(64)); }
  bool operator==(const AlignedAllocator&) const { return true; }
};
using AlignedDoubles = std::vector<double, AlignedAllocator<double>>;

class ClusterList {
 public:
  static constexpr int kSize = kClusterSize;

  // Sorts the atoms into clusters and builds the (outer) tiles closer than rlist; prune() must
  // follow before the kernels run. pos is flat xyz in
  // atom order (periodic: wrapped into [0, L)); split: atoms [0, split) are side 0, the rest
  // side 1 (the cross interaction of core.hpp). nthreads: the build's threads and the number
  // of the kernel's work ranges; the list itself does not depend on it.
  // test, prune: the atom-level tile tests of the kernel family in use.
  void build(const double* pos, int n, const Box& box, double rlist, int split, int nthreads,
             TileTest test, EntryPrune prune);
  // Copies the atom positions into the packed cluster coordinates (each force evaluation).
  void gather(const double* pos, int nthreads);
  // The same for slot s alone (a caller's own parallel loop; fillers keep their place).
  void gather_slot(const double* pos, int s) {
    const int at = perm_[s];
    if (at < 0) return;
    double* q = &xq_[12 * static_cast<std::size_t>(s / kSize) + s % kSize];
    q[0] = pos[3 * at];
    q[4] = pos[3 * at + 1];
    q[8] = pos[3 * at + 2];
  }
  // The inner list: the outer tiles with an atom pair closer than rlist_in now (after gather).
  void prune(double rlist_in, int nthreads);

  int clusters() const { return nclusters_; }
  int slots() const { return nclusters_ * kSize; }
  const int* perm() const { return perm_.data(); }  // slot -> atom, -1 = filler
  const double* coords() const { return xq_.data(); }
  double* coords() { return xq_.data(); }  // the integrator's, between searches
  const double* sides() const { return side_.data(); }
  const double* shift(int s) const { return &shifts_[3 * s]; }
  const std::vector<ClusterEntry>& entries() const { return entries_; }
  const std::vector<int>& j_clusters() const { return jc_; }
  // Work range t of the kernel: entries [range[t], range[t + 1]).
  const std::vector<int>& ranges() const { return ranges_; }
  // Blocks of kBlock clusters the entries of work range t write forces to (its i-clusters and
  // j-clusters): 1 = touched. Only these are zeroed and summed in the force reduction (the
  // others of that range's buffer stay zero in exact arithmetic, and are read as 0.0).
  static constexpr int kBlock = 8;
  const std::vector<std::uint8_t>& touched(int t) const { return touched_[t]; }
  int blocks() const { return (nclusters_ + kBlock - 1) / kBlock; }
  // The slots of the i-clusters of work range t (entries are in i-cluster order): the part of
  // the gather and the reduction a thread takes, so that it mostly reads lines it wrote.
  std::pair<int, int> owned_slots(int t) const {
    const auto first = [&](int r) {
      if (r == 0) return 0;
      const int e = ranges_[r];
      return e < static_cast<int>(entries_.size()) ? entries_[e].ci : nclusters_;
    };
    const int last = static_cast<int>(ranges_.size()) - 1;
    return {kSize * first(t), t + 1 >= last ? slots() : kSize * first(t + 1)};
  }
  std::size_t tiles() const { return jc_.size(); }  // inner
  std::size_t outer_tiles() const { return outer_jc_.size(); }

  // Calls fn(i, j, shift) for every atom pair of every tile, each pair once (also those
  // beyond rc: callers filter by distance). d = x_i - x_j - shift is the pair's separation.
  template <class Fn>
  void for_each_pair(Fn&& fn) const {
    for (const ClusterEntry& e : entries_) {
      const double* s = shift(e.shift);
      for (int k = e.j0; k < e.j1; ++k) {
        const bool self = e.self && k == e.j0;
        for (int p = 0; p < kSize; ++p)
          for (int q = self ? p + 1 : 0; q < kSize; ++q) {
            const int a = perm_[kSize * e.ci + p], b = perm_[kSize * jc_[k] + q];
            if (a >= 0 && b >= 0) fn(a, b, s);
          }
      }
    }
  }

 private:
  struct Column {
    std::uint64_t key;  // open: (cy << 32) | cx; periodic: cy * m + cx
    int c0, c1;         // its clusters
    int cx, cy;
  };
  struct Grid;
  void sort_into_columns(const double* pos, int n, const Grid& g, int split, int nthreads);
  void pack_column(const double* pos, int col, int split);
  void find_tiles(const Grid& g, double rlist, int nthreads);
  void find_tiles_of(int ci, const Grid& g, double rlist, std::vector<ClusterEntry>& out,
                     std::vector<int>& jout) const;
  int find_column(std::uint64_t key) const;  // -1: no such column
  int first_reaching(const Column& c, double zl) const;
  // Ranges [r[t], r[t + 1]) of the entries of about equal cost (cluster_tiles.cpp).
  static void split_by_cost(const std::vector<ClusterEntry>& entries, std::size_t tiles,
                            int nranges, std::vector<int>& r);
  // one thread's part of a list; a cache line each: the vectors' ends move at every entry, and
  // two threads' parts side by side shared a line (false sharing)
  struct alignas(64) TileScratch {
    std::vector<ClusterEntry> entries;
    std::vector<int> jc;
  };
  // part_ cleared for n parts, their capacity kept (no allocation at each prune).
  std::vector<TileScratch>& scratch(int n);
  static void join(const std::vector<TileScratch>& part, std::vector<ClusterEntry>& entries,
                   std::vector<int>& jc, int nthreads);

  int nclusters_ = 0;
  std::vector<int> perm_;
  AlignedDoubles xq_;         // packed coordinates, 12 per cluster [sigma]
  std::vector<double> side_;  // per slot: 0 or 1 (the split), fillers 0
  std::vector<double> bbox_;  // per cluster: xlo ylo zlo xhi yhi zhi [sigma]
  std::vector<int> col_of_;   // per cluster: its column
  std::vector<Column> columns_;
  std::vector<int> dense_col_;  // periodic: column of key cy * m + cx, -1 = empty
  std::vector<ClusterEntry> outer_entries_, entries_;  // outer (search) and inner (pruned)
  std::vector<int> outer_jc_, jc_;
  std::vector<int> ranges_;        // of the inner entries: the kernel's
  std::vector<int> outer_ranges_;  // of the outer entries: the prune's
  std::vector<TileScratch> part_;
  std::vector<std::vector<std::uint8_t>> touched_;  // per work range, per block
  void mark_touched(int nranges);
  std::array<double, 81> shifts_{};
  TileTest tile_test_ = tile_within_scalar;
  EntryPrune entry_prune_ = prune_entry_scalar;
};

}  // namespace maic::md
