// The cluster-pair force kernels (cluster_list.hpp has the list they walk). This header is
// shared by files compiled for different instruction sets (cluster_kernel_avx2.cpp is built
// with -mavx2 -mfma), so it holds plain types only: no standard-library templates whose inline
// copies an AVX2 file could emit and the linker could then pick for the portable code.
//
// Each kernel adds the tile forces of its entries to a packed per-cluster force buffer f (12
// doubles per cluster, as the coordinates) and, in the energy variants, sets pe and vir:
//   F_ij = s_ij 24 [2 (1/r)^12 - (1/r)^6] / r^2 (r_i - r_j)                        [epsilon/sigma]
//   pe   = sum_pairs s_ij (4 [(1/r)^12 - (1/r)^6] - phi(rc))                       [epsilon]
//   vir  = sum_pairs r_ij . F_ij                                                    [epsilon]
// for pairs with r < rc (core.hpp: LJ, Jones 1924; shift as Allen & Tildesley 1987 sec. 5.2.3),
// s_ij = epsilon_12 across the split and 1 otherwise (cross = false: s = 1 everywhere).
#pragma once

namespace maic::md {

constexpr int kClusterSize = 4;

// One i-cluster against a run of j-clusters under one image shift: j-clusters
// j_clusters[j0..j1) with j_x = x_j + shift. self: the first one is ci itself with no shift
// (only its pairs p < q count).
struct ClusterEntry {
  int ci = 0, shift = 13, j0 = 0, j1 = 0;
  int self = 0;
};

struct ClusterKernelArgs {
  const ClusterEntry* entries = nullptr;
  int e0 = 0, e1 = 0;               // the entries of this call
  const int* jc = nullptr;          // j-clusters
  const double* xq = nullptr;       // packed coordinates [sigma]
  const double* side = nullptr;     // per slot: 0 or 1 (the split)
  const double* shifts = nullptr;   // 27 image shifts, xyz [sigma]
  double* f = nullptr;              // packed forces, added to [epsilon/sigma]
  double rc2 = 6.25, eshift = 0.0;  // cutoff^2 [sigma^2], phi(rc) [epsilon]
  double e12 = 1.0;                 // epsilon_12 [epsilon]
  bool cross = false;
  double pe = 0.0, vir = 0.0;  // energy variants: outputs [epsilon]
};

using ClusterKernel = void (*)(ClusterKernelArgs&);

// The list's atom-level test: whether any of the 16 atom pairs of tile (ci, cj + shift) is
// closer than sqrt(rl2) [sigma^2] (fillers are parked far away and never are; xq packed).
using TileTest = bool (*)(const double* xq, int ci, int cj, const double* shift, double rl2);
bool tile_within_scalar(const double* xq, int ci, int cj, const double* shift, double rl2);
bool tile_within_avx2(const double* xq, int ci, int cj, const double* shift, double rl2);

// The pruning of one entry: writes to out the j-clusters of jc[0..n) whose tile with ci (under
// the shift) has an atom pair closer than sqrt(rl2), in order; returns how many.
using EntryPrune = int (*)(const double* xq, int ci, const int* jc, int n, const double* shift,
                           double rl2, int* out);
int prune_entry_scalar(const double* xq, int ci, const int* jc, int n, const double* shift,
                       double rl2, int* out);
int prune_entry_avx2(const double* xq, int ci, const int* jc, int n, const double* shift,
                     double rl2, int* out);

// Portable scalar kernels (any CPU): the same tiles, one pair at a time.
void cluster_forces_scalar(ClusterKernelArgs& a);
void cluster_energy_scalar(ClusterKernelArgs& a);

// AVX2 + FMA kernels (4 doubles a vector: one j-cluster per vector, the 4 i-atoms unrolled).
// Present only when the build targets x86-64; avx2_kernels_built() says whether they are.
bool avx2_kernels_built();
void cluster_forces_avx2(ClusterKernelArgs& a);
void cluster_energy_avx2(ClusterKernelArgs& a);

// AVX-512 kernels (8 doubles a vector: two i-atoms against a j-cluster, GROMACS's 2xMM form),
// with the AVX2 list tests. avx512_kernels_built() says whether they are present.
bool avx512_kernels_built();
void cluster_forces_avx512(ClusterKernelArgs& a);
void cluster_energy_avx512(ClusterKernelArgs& a);

}  // namespace maic::md
