// The AVX2 + FMA cluster-pair kernels (cluster_kernel.hpp has the formulas; the tile scheme is
// GROMACS's 4xM kernel with M = 4, Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641). This
// file alone is compiled with -mavx2 -mfma -ffp-contract=off (plugins/md/CMakeLists.txt) and is
// entered only after the CPU was checked (core.cpp), so the default build stays portable. It
// includes no standard-library header: see cluster_kernel.hpp for why.
//
// Per tile: the 4 i-atoms are broadcast into registers once per entry, the j-cluster's x, y, z
// are one aligned load each; the cutoff is a mask (no branch per pair), 1/r^2 an IEEE division
// (the same rounding as the scalar code's), and the FMAs are explicit, so a run is
// bit-reproducible on any AVX2 CPU. j-forces are subtracted per tile, the i-forces summed in
// registers and reduced once per entry in a fixed lane order.
#include "engine/cluster_kernel.hpp"

#if defined(__x86_64__) && defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>

namespace maic::md {

namespace {

struct Consts {
  __m256d rc2, one, two, c4, c24, eshift, e12;
  explicit Consts(const ClusterKernelArgs& a)
      : rc2(_mm256_set1_pd(a.rc2)),
        one(_mm256_set1_pd(1.0)),
        two(_mm256_set1_pd(2.0)),
        c4(_mm256_set1_pd(4.0)),
        c24(_mm256_set1_pd(24.0)),
        eshift(_mm256_set1_pd(a.eshift)),
        e12(_mm256_set1_pd(a.e12)) {}
};

// The i side of an entry: 4 atoms (minus the shift), their forces, their split sides.
struct IRows {
  __m256d x[4], y[4], z[4], s[4], fx[4], fy[4], fz[4];
};

struct Sums {
  __m256d pe = _mm256_setzero_pd(), vir = _mm256_setzero_pd();
};

// lanes q > p of row p: the self tile's pairs p < q
inline __m256d upper_mask(int p) {
  const long long m = -1;
  switch (p) {
    case 0:
      return _mm256_castsi256_pd(_mm256_set_epi64x(m, m, m, 0));
    case 1:
      return _mm256_castsi256_pd(_mm256_set_epi64x(m, m, 0, 0));
    default:
      return _mm256_castsi256_pd(_mm256_set_epi64x(m, 0, 0, 0));
  }
}

// The sum of the 4 lanes, always as (l0 + l2) + (l1 + l3).
inline double lane_sum(__m256d v) {
  const __m128d h = _mm_add_pd(_mm256_castpd256_pd128(v), _mm256_extractf128_pd(v, 1));
  return _mm_cvtsd_f64(_mm_add_sd(h, _mm_unpackhi_pd(h, h)));
}

template <bool Energy, bool Cross, bool Self>
inline void tile(const ClusterKernelArgs& a, const Consts& k, IRows& r, Sums& sum, int cj) {
  const double* xj = a.xq + 12 * cj;
  const __m256d jx = _mm256_load_pd(xj), jy = _mm256_load_pd(xj + 4), jz = _mm256_load_pd(xj + 8);
  __m256d js = _mm256_setzero_pd();
  if constexpr (Cross) js = _mm256_loadu_pd(a.side + kClusterSize * cj);
  __m256d tx = _mm256_setzero_pd(), ty = tx, tz = tx;
  constexpr int rows = Self ? 3 : 4;  // the self tile's last row has no q > p
  for (int p = 0; p < rows; ++p) {
    const __m256d dx = _mm256_sub_pd(r.x[p], jx), dy = _mm256_sub_pd(r.y[p], jy),
                  dz = _mm256_sub_pd(r.z[p], jz);
    const __m256d r2 = _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx)));
    __m256d m = _mm256_cmp_pd(r2, k.rc2, _CMP_LT_OQ);
    if constexpr (Self) m = _mm256_and_pd(m, upper_mask(p));
    const __m256d ri2 = _mm256_and_pd(m, _mm256_div_pd(k.one, r2));
    const __m256d sr6 = _mm256_mul_pd(_mm256_mul_pd(ri2, ri2), ri2);
    // 24 sr6 (2 sr6 - 1) / r^2: |F|/r [epsilon/sigma^2]
    __m256d fr = _mm256_mul_pd(_mm256_mul_pd(k.c24, sr6),
                               _mm256_mul_pd(_mm256_fmsub_pd(k.two, sr6, k.one), ri2));
    __m256d s = k.one;
    if constexpr (Cross) {
      s = _mm256_blendv_pd(k.one, k.e12, _mm256_cmp_pd(r.s[p], js, _CMP_NEQ_OQ));
      fr = _mm256_mul_pd(fr, s);
    }
    if constexpr (Energy) {
      const __m256d phi = _mm256_sub_pd(
          _mm256_mul_pd(_mm256_mul_pd(k.c4, sr6), _mm256_sub_pd(sr6, k.one)), k.eshift);
      sum.pe = _mm256_add_pd(sum.pe, _mm256_and_pd(m, Cross ? _mm256_mul_pd(s, phi) : phi));
      sum.vir = _mm256_fmadd_pd(fr, r2, sum.vir);
    }
    const __m256d fx = _mm256_mul_pd(fr, dx), fy = _mm256_mul_pd(fr, dy),
                  fz = _mm256_mul_pd(fr, dz);
    r.fx[p] = _mm256_add_pd(r.fx[p], fx);
    r.fy[p] = _mm256_add_pd(r.fy[p], fy);
    r.fz[p] = _mm256_add_pd(r.fz[p], fz);
    tx = _mm256_add_pd(tx, fx);
    ty = _mm256_add_pd(ty, fy);
    tz = _mm256_add_pd(tz, fz);
  }
  double* fj = a.f + 12 * cj;
  _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), tx));
  _mm256_store_pd(fj + 4, _mm256_sub_pd(_mm256_load_pd(fj + 4), ty));
  _mm256_store_pd(fj + 8, _mm256_sub_pd(_mm256_load_pd(fj + 8), tz));
}

template <bool Energy, bool Cross>
void entries(ClusterKernelArgs& a) {
  const Consts k(a);
  Sums sum;
  for (int e = a.e0; e < a.e1; ++e) {
    const ClusterEntry& en = a.entries[e];
    const double* xi = a.xq + 12 * en.ci;
    const double* sh = a.shifts + 3 * en.shift;
    IRows r;
    for (int p = 0; p < kClusterSize; ++p) {
      r.x[p] = _mm256_set1_pd(xi[p] - sh[0]);
      r.y[p] = _mm256_set1_pd(xi[4 + p] - sh[1]);
      r.z[p] = _mm256_set1_pd(xi[8 + p] - sh[2]);
      r.s[p] = _mm256_set1_pd(Cross ? a.side[kClusterSize * en.ci + p] : 0.0);
      r.fx[p] = r.fy[p] = r.fz[p] = _mm256_setzero_pd();
    }
    int j = en.j0;
    if (en.self) tile<Energy, Cross, true>(a, k, r, sum, a.jc[j++]);
    for (; j < en.j1; ++j) tile<Energy, Cross, false>(a, k, r, sum, a.jc[j]);
    double* fi = a.f + 12 * en.ci;
    for (int p = 0; p < kClusterSize; ++p) {
      fi[p] += lane_sum(r.fx[p]);
      fi[4 + p] += lane_sum(r.fy[p]);
      fi[8 + p] += lane_sum(r.fz[p]);
    }
  }
  a.pe = lane_sum(sum.pe);
  a.vir = lane_sum(sum.vir);
}

}  // namespace

bool avx2_kernels_built() {
  return true;
}

// The list's tile test (cluster_kernel.hpp): the 4 rows' squared distances to the j-cluster,
// their lane-wise minimum against rl2.
bool tile_within_avx2(const double* xq, int ci, int cj, const double* s, double rl2) {
  const double* xi = xq + 12 * ci;
  const double* xj = xq + 12 * cj;
  const __m256d jx = _mm256_load_pd(xj), jy = _mm256_load_pd(xj + 4), jz = _mm256_load_pd(xj + 8);
  __m256d m = _mm256_set1_pd(rl2);
  for (int p = 0; p < kClusterSize; ++p) {
    const __m256d dx = _mm256_sub_pd(_mm256_set1_pd(xi[p] - s[0]), jx);
    const __m256d dy = _mm256_sub_pd(_mm256_set1_pd(xi[4 + p] - s[1]), jy);
    const __m256d dz = _mm256_sub_pd(_mm256_set1_pd(xi[8 + p] - s[2]), jz);
    m = _mm256_min_pd(m, _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx))));
  }
  return _mm256_movemask_pd(_mm256_cmp_pd(m, _mm256_set1_pd(rl2), _CMP_LT_OQ)) != 0;
}
void cluster_forces_avx2(ClusterKernelArgs& a) {
  a.cross ? entries<false, true>(a) : entries<false, false>(a);
}
void cluster_energy_avx2(ClusterKernelArgs& a) {
  a.cross ? entries<true, true>(a) : entries<true, false>(a);
}

// The i-cluster broadcast once for the entry; each j-cluster's tile test as above, appended
// without a branch (its outcome is unpredictable: a jump would be mispredicted half the time).
int prune_entry_avx2(const double* xq, int ci, const int* jc, int n, const double* s, double rl2,
                     int* out) {
  const double* xi = xq + 12 * ci;
  __m256d ix[4], iy[4], iz[4];
  for (int p = 0; p < kClusterSize; ++p) {
    ix[p] = _mm256_set1_pd(xi[p] - s[0]);
    iy[p] = _mm256_set1_pd(xi[4 + p] - s[1]);
    iz[p] = _mm256_set1_pd(xi[8 + p] - s[2]);
  }
  const __m256d lim = _mm256_set1_pd(rl2);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const double* xj = xq + 12 * jc[k];
    const __m256d jx = _mm256_load_pd(xj), jy = _mm256_load_pd(xj + 4), jz = _mm256_load_pd(xj + 8);
    __m256d r2min = lim;
    for (int p = 0; p < kClusterSize; ++p) {
      const __m256d dx = _mm256_sub_pd(ix[p], jx), dy = _mm256_sub_pd(iy[p], jy),
                    dz = _mm256_sub_pd(iz[p], jz);
      r2min = _mm256_min_pd(
          r2min, _mm256_fmadd_pd(dz, dz, _mm256_fmadd_pd(dy, dy, _mm256_mul_pd(dx, dx))));
    }
    out[m] = jc[k];
    m += _mm256_movemask_pd(_mm256_cmp_pd(r2min, lim, _CMP_LT_OQ)) != 0 ? 1 : 0;
  }
  return m;
}

}  // namespace maic::md

#else  // not an x86-64 build with AVX2 flags: the kernels are absent (never selected)

namespace maic::md {
bool avx2_kernels_built() {
  return false;
}
bool tile_within_avx2(const double* xq, int ci, int cj, const double* s, double rl2) {
  return tile_within_scalar(xq, ci, cj, s, rl2);
}
int prune_entry_avx2(const double* xq, int ci, const int* jc, int n, const double* s, double rl2,
                     int* out) {
  return prune_entry_scalar(xq, ci, jc, n, s, rl2, out);
}
void cluster_forces_avx2(ClusterKernelArgs& a) {
  cluster_forces_scalar(a);
}
void cluster_energy_avx2(ClusterKernelArgs& a) {
  cluster_energy_scalar(a);
}
}  // namespace maic::md

#endif
