// The AVX-512 cluster-pair kernels (cluster_kernel.hpp has the formulas). The tile scheme is
// GROMACS's 2xMM kernel (Páll & Hess, Comput. Phys. Commun. 184 (2013) 2641; the GROMACS
// manual, "Nonbonded kernels"): a 512-bit register holds 8 doubles, twice a j-cluster of 4, so
// each register pairs two i-atoms with the 4 j-atoms and a 4 x 4 tile is 2 rows instead of the
// AVX2 kernel's 4. This file alone is compiled with -mavx512f -mfma -ffp-contract=off
// (plugins/md/CMakeLists.txt) and is entered only after the CPU was checked
// (core_cluster.cpp), so the default build stays portable. It includes no standard-library
// header: see cluster_kernel.hpp for why.
//
// Per tile: the i-atom pairs (0, 1) and (2, 3) are broadcast once per entry, the j-cluster's
// x, y, z are one aligned 256-bit load each, copied into both halves. The cutoff is a mask
// register, 1/r^2 an IEEE division of the lanes in range, the FMAs explicit: a run is
// bit-reproducible on any AVX-512 CPU. Each lane accumulates the i-force of its (i, j) pair
// over the tiles in the AVX2 kernel's order, and the i-forces are reduced with its lane order,
// so they have its bits; the j-forces sum rows (0 + 2) + (1 + 3) instead of ((0 + 1) + 2) + 3,
// and the energy and virial sum 8 lanes, so those differ from the AVX2 kernel's in the last
// bits (docs/performance.md, "MD force kernels").
#include "engine/cluster_kernel.hpp"

#if defined(__x86_64__) && defined(__AVX512F__) && defined(__FMA__)
// GCC 12's AVX-512 intrinsics start many operations from a self-initialised "undefined" register
// and then warn that it may be used uninitialised (GCC bug 105593, fixed in GCC 13): a false
// alarm in the system header, silenced for this file only.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <immintrin.h>

namespace maic::md {

namespace {

struct Consts {
  __m512d rc2, one, two, c4, c24, eshift, e12;
  explicit Consts(const ClusterKernelArgs& a)
      : rc2(_mm512_set1_pd(a.rc2)),
        one(_mm512_set1_pd(1.0)),
        two(_mm512_set1_pd(2.0)),
        c4(_mm512_set1_pd(4.0)),
        c24(_mm512_set1_pd(24.0)),
        eshift(_mm512_set1_pd(a.eshift)),
        e12(_mm512_set1_pd(a.e12)) {}
};

// The i side of an entry: row r holds i-atom 2r in lanes 0-3 and i-atom 2r + 1 in lanes 4-7.
struct IRows {
  __m512d x[2], y[2], z[2], s[2], fx[2], fy[2], fz[2];
};

struct Sums {
  __m512d pe = _mm512_setzero_pd(), vir = _mm512_setzero_pd();
};

// Lanes a (0-3) and b (4-7) of one register, as the 8 lanes of two i-atoms.
inline __m512d pair_of(double a, double b) {
  return _mm512_mask_blend_pd(0xF0, _mm512_set1_pd(a), _mm512_set1_pd(b));
}

inline __m256d high_half(__m512d v) {
  return _mm512_extractf64x4_pd(v, 1);
}

// The self tile's pairs p < q: row 0 is atoms 0 (q = 1..3: lanes 1-3) and 1 (q = 2, 3: lanes
// 6, 7); row 1 is atoms 2 (q = 3: lane 3) and 3 (none).
constexpr __mmask8 kUpper[2] = {0xCE, 0x08};

// The sum of lanes 0-3 (half 0) or 4-7 (half 1), as the AVX2 kernel's (l0 + l2) + (l1 + l3).
inline double half_sum(__m512d v, int half) {
  const __m256d h = half ? high_half(v) : _mm512_castpd512_pd256(v);
  const __m128d s = _mm_add_pd(_mm256_castpd256_pd128(h), _mm256_extractf128_pd(h, 1));
  return _mm_cvtsd_f64(_mm_add_sd(s, _mm_unpackhi_pd(s, s)));
}

// All 8 lanes: the two halves' sums added, half 0 first.
inline double lane_sum(__m512d v) {
  return half_sum(v, 0) + half_sum(v, 1);
}

// The 4 doubles at p in both halves.
inline __m512d both_halves(const double* p) {
  return _mm512_broadcast_f64x4(_mm256_loadu_pd(p));
}

template <bool Energy, bool Cross, bool Self>
inline void tile(const ClusterKernelArgs& a, const Consts& k, IRows& r, Sums& sum, int cj) {
  const double* xj = a.xq + 12 * cj;
  const __m512d jx = both_halves(xj), jy = both_halves(xj + 4), jz = both_halves(xj + 8);
  __m512d js = _mm512_setzero_pd();
  if constexpr (Cross) js = both_halves(a.side + kClusterSize * cj);
  __m512d tx = _mm512_setzero_pd(), ty = tx, tz = tx;
  constexpr int rows = 2;
  for (int w = 0; w < rows; ++w) {
    const __m512d dx = _mm512_sub_pd(r.x[w], jx), dy = _mm512_sub_pd(r.y[w], jy),
                  dz = _mm512_sub_pd(r.z[w], jz);
    const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
    __mmask8 m = _mm512_cmp_pd_mask(r2, k.rc2, _CMP_LT_OQ);
    if constexpr (Self) m &= kUpper[w];
    const __m512d ri2 = _mm512_maskz_div_pd(m, k.one, r2);
    const __m512d sr6 = _mm512_mul_pd(_mm512_mul_pd(ri2, ri2), ri2);
    // 24 sr6 (2 sr6 - 1) / r^2: |F|/r [epsilon/sigma^2]
    __m512d fr = _mm512_mul_pd(_mm512_mul_pd(k.c24, sr6),
                               _mm512_mul_pd(_mm512_fmsub_pd(k.two, sr6, k.one), ri2));
    __m512d s = k.one;
    if constexpr (Cross) {
      s = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(r.s[w], js, _CMP_NEQ_OQ), k.one, k.e12);
      fr = _mm512_mul_pd(fr, s);
    }
    if constexpr (Energy) {
      const __m512d phi = _mm512_sub_pd(
          _mm512_mul_pd(_mm512_mul_pd(k.c4, sr6), _mm512_sub_pd(sr6, k.one)), k.eshift);
      sum.pe = _mm512_add_pd(sum.pe, _mm512_maskz_mov_pd(m, Cross ? _mm512_mul_pd(s, phi) : phi));
      sum.vir = _mm512_fmadd_pd(fr, r2, sum.vir);
    }
    const __m512d fx = _mm512_mul_pd(fr, dx), fy = _mm512_mul_pd(fr, dy),
                  fz = _mm512_mul_pd(fr, dz);
    r.fx[w] = _mm512_add_pd(r.fx[w], fx);
    r.fy[w] = _mm512_add_pd(r.fy[w], fy);
    r.fz[w] = _mm512_add_pd(r.fz[w], fz);
    tx = _mm512_add_pd(tx, fx);
    ty = _mm512_add_pd(ty, fy);
    tz = _mm512_add_pd(tz, fz);
  }
  // the j-atoms' share: rows (0 + 2) in the low half, (1 + 3) in the high half, then added
  const auto fold = [](__m512d v) {
    return _mm256_add_pd(_mm512_castpd512_pd256(v), high_half(v));
  };
  double* fj = a.f + 12 * cj;
  _mm256_store_pd(fj, _mm256_sub_pd(_mm256_load_pd(fj), fold(tx)));
  _mm256_store_pd(fj + 4, _mm256_sub_pd(_mm256_load_pd(fj + 4), fold(ty)));
  _mm256_store_pd(fj + 8, _mm256_sub_pd(_mm256_load_pd(fj + 8), fold(tz)));
}

template <bool Energy, bool Cross>
void entries(ClusterKernelArgs& a) {
  const Consts k(a);
  Sums sum;
  for (int e = a.e0; e < a.e1; ++e) {
    const ClusterEntry& en = a.entries[e];
    const double* xi = a.xq + 12 * en.ci;
    const double* sh = a.shifts + 3 * en.shift;
    const double* si = a.side + kClusterSize * en.ci;
    IRows r;
    for (int w = 0; w < 2; ++w) {
      const int p = 2 * w;
      r.x[w] = pair_of(xi[p] - sh[0], xi[p + 1] - sh[0]);
      r.y[w] = pair_of(xi[4 + p] - sh[1], xi[4 + p + 1] - sh[1]);
      r.z[w] = pair_of(xi[8 + p] - sh[2], xi[8 + p + 1] - sh[2]);
      r.s[w] = Cross ? pair_of(si[p], si[p + 1]) : _mm512_setzero_pd();
      r.fx[w] = r.fy[w] = r.fz[w] = _mm512_setzero_pd();
    }
    int j = en.j0;
    if (en.self) tile<Energy, Cross, true>(a, k, r, sum, a.jc[j++]);
    for (; j < en.j1; ++j) tile<Energy, Cross, false>(a, k, r, sum, a.jc[j]);
    double* fi = a.f + 12 * en.ci;
    for (int p = 0; p < kClusterSize; ++p) {
      fi[p] += half_sum(r.fx[p / 2], p % 2);
      fi[4 + p] += half_sum(r.fy[p / 2], p % 2);
      fi[8 + p] += half_sum(r.fz[p / 2], p % 2);
    }
  }
  a.pe = lane_sum(sum.pe);
  a.vir = lane_sum(sum.vir);
}

}  // namespace

bool avx512_kernels_built() {
  return true;
}
void cluster_forces_avx512(ClusterKernelArgs& a) {
  a.cross ? entries<false, true>(a) : entries<false, false>(a);
}
void cluster_energy_avx512(ClusterKernelArgs& a) {
  a.cross ? entries<true, true>(a) : entries<true, false>(a);
}

}  // namespace maic::md

#else  // not an x86-64 build with AVX-512 flags: the kernels are absent (never selected)

namespace maic::md {
bool avx512_kernels_built() {
  return false;
}
void cluster_forces_avx512(ClusterKernelArgs& a) {
  cluster_forces_scalar(a);
}
void cluster_energy_avx512(ClusterKernelArgs& a) {
  cluster_energy_scalar(a);
}
}  // namespace maic::md

#endif
