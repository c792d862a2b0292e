// The portable cluster-pair kernels: the tiles of cluster_list.hpp one pair at a time, in
// plain C++ (formulas in cluster_kernel.hpp). They run on any CPU and check the list and the
// AVX2 kernels in the tests (kernel "cluster"); production without AVX2 takes the atom list.
#include "engine/cluster_kernel.hpp"

namespace maic::md {

namespace {

template <bool Energy>
void entries(ClusterKernelArgs& a) {
  double pe = 0.0, vir = 0.0;
  for (int e = a.e0; e < a.e1; ++e) {
    const ClusterEntry& en = a.entries[e];
    const double* xi = a.xq + 12 * en.ci;
    const double* sh = a.shifts + 3 * en.shift;
    double* fi = a.f + 12 * en.ci;
    for (int j = en.j0; j < en.j1; ++j) {
      const int cj = a.jc[j];
      const double* xj = a.xq + 12 * cj;
      double* fj = a.f + 12 * cj;
      const bool self = en.self && j == en.j0;
      for (int p = 0; p < kClusterSize; ++p)
        for (int q = self ? p + 1 : 0; q < kClusterSize; ++q) {
          const double dx = xi[p] - sh[0] - xj[q], dy = xi[4 + p] - sh[1] - xj[4 + q],
                       dz = xi[8 + p] - sh[2] - xj[8 + q];
          const double r2 = dx * dx + dy * dy + dz * dz;
          if (!(r2 < a.rc2)) continue;
          const double ri2 = 1.0 / r2, sr6 = ri2 * ri2 * ri2;
          const double s =
              a.cross && a.side[kClusterSize * en.ci + p] != a.side[kClusterSize * cj + q] ? a.e12
                                                                                           : 1.0;
          const double fr = s * 24.0 * sr6 * (2.0 * sr6 - 1.0) * ri2;  // [epsilon/sigma^2]
          if constexpr (Energy) {
            pe += s * (4.0 * sr6 * (sr6 - 1.0) - a.eshift);
            vir += fr * r2;
          }
          fi[p] += fr * dx;
          fi[4 + p] += fr * dy;
          fi[8 + p] += fr * dz;
          fj[q] -= fr * dx;
          fj[4 + q] -= fr * dy;
          fj[8 + q] -= fr * dz;
        }
    }
  }
  a.pe = pe;
  a.vir = vir;
}

}  // namespace

// The smallest of the 16 squared distances, without branches so that the compiler vectorises
// it (the self tile always passes: its diagonal pairs have r = 0, and the kernels mask them).
bool tile_within_scalar(const double* xq, int ci, int cj, const double* s, double rl2) {
  const double* xi = xq + 12 * ci;
  const double* xj = xq + 12 * cj;
  double m = rl2;
  for (int p = 0; p < kClusterSize; ++p) {
    const double x = xi[p] - s[0], y = xi[4 + p] - s[1], z = xi[8 + p] - s[2];
    for (int q = 0; q < kClusterSize; ++q) {
      const double dx = x - xj[q], dy = y - xj[4 + q], dz = z - xj[8 + q];
      const double r2 = dx * dx + dy * dy + dz * dz;
      m = r2 < m ? r2 : m;
    }
  }
  return m < rl2;
}

int prune_entry_scalar(const double* xq, int ci, const int* jc, int n, const double* s, double rl2,
                       int* out) {
  int m = 0;
  for (int k = 0; k < n; ++k) {
    out[m] = jc[k];
    m += tile_within_scalar(xq, ci, jc[k], s, rl2) ? 1 : 0;
  }
  return m;
}

void cluster_forces_scalar(ClusterKernelArgs& a) {
  entries<false>(a);
}
void cluster_energy_scalar(ClusterKernelArgs& a) {
  entries<true>(a);
}

}  // namespace maic::md
