#include "engine/dipole_pairs.hpp"

#include <cmath>

namespace maic::dem {

namespace {

// Cut = false (no cutoff, the default) leaves the inner loop branch-free, so that GCC vectorises
// it (with -fno-math-errno for the square root; see plugins/dem/CMakeLists.txt).
template <bool Cut>
void pairs(int nm, double rc2, const double* __restrict px, const double* __restrict py,
           const double* __restrict pz, const double* __restrict mx, const double* __restrict my,
           const double* __restrict mz, double* __restrict fx, double* __restrict fy,
           double* __restrict fz, double* __restrict tx, double* __restrict ty,
           double* __restrict tz) {
  constexpr double k = kMu0 / (4.0 * 3.14159265358979323846);
  (void)rc2;
  for (int a = 0; a < nm; ++a) {
    const double xa = px[a], ya = py[a], za = pz[a], ma = mx[a], mb = my[a], mc = mz[a];
    double sfx = 0.0, sfy = 0.0, sfz = 0.0, stx = 0.0, sty = 0.0, stz = 0.0;
#pragma omp simd reduction(+ : sfx, sfy, sfz, stx, sty, stz)
    for (int b = a + 1; b < nm; ++b) {
      // r = x_a - x_b; see dipole_pair for the formulas
      const double rx = xa - px[b], ry = ya - py[b], rz = za - pz[b];
      const double r2 = rx * rx + ry * ry + rz * rz;
      const double ir2 = 1.0 / r2;
      double c = k * ir2 * std::sqrt(ir2);
      if constexpr (Cut) c = r2 < rc2 ? c : 0.0;        // a compare keeps GCC from vectorising
      const double nx = mx[b], ny = my[b], nz = mz[b];  // m_b
      const double da = ma * rx + mb * ry + mc * rz;    // m_a . r
      const double db = nx * rx + ny * ry + nz * rz;    // m_b . r
      const double mm = ma * nx + mb * ny + mc * nz;
      const double cf = 3.0 * c * ir2, cr = mm - 5.0 * da * db * ir2;
      const double gx = cf * (da * nx + db * ma + cr * rx);
      const double gy = cf * (da * ny + db * mb + cr * ry);
      const double gz = cf * (da * nz + db * mc + cr * rz);
      // m_a x m_b, m_a x r, m_b x r
      const double qx = mb * nz - mc * ny, qy = mc * nx - ma * nz, qz = ma * ny - mb * nx;
      const double ax = mb * rz - mc * ry, ay = mc * rx - ma * rz, az = ma * ry - mb * rx;
      const double bx = ny * rz - nz * ry, by = nz * rx - nx * rz, bz = nx * ry - ny * rx;
      const double sa = 3.0 * db * ir2, sb = 3.0 * da * ir2;
      sfx += gx;
      sfy += gy;
      sfz += gz;
      stx += c * (sa * ax - qx);
      sty += c * (sa * ay - qy);
      stz += c * (sa * az - qz);
      fx[b] -= gx;
      fy[b] -= gy;
      fz[b] -= gz;
      tx[b] += c * (sb * bx + qx);
      ty[b] += c * (sb * by + qy);
      tz[b] += c * (sb * bz + qz);
    }
    fx[a] += sfx;
    fy[a] += sfy;
    fz[a] += sfz;
    tx[a] += stx;
    ty[a] += sty;
    tz[a] += stz;
  }
}

}  // namespace

void DipolePairs::compute(const std::vector<Eigen::Vector3d>& x,
                          const std::vector<Eigen::Vector3d>& m, double cutoff,
                          std::vector<Eigen::Vector3d>& f, std::vector<Eigen::Vector3d>& t) {
  const int nm = static_cast<int>(x.size());
  for (auto* v : {&px_, &py_, &pz_, &mx_, &my_, &mz_}) v->resize(static_cast<std::size_t>(nm));
  for (auto* v : {&fx_, &fy_, &fz_, &tx_, &ty_, &tz_}) v->assign(static_cast<std::size_t>(nm), 0.0);
  for (int a = 0; a < nm; ++a) {
    px_[a] = x[a].x();
    py_[a] = x[a].y();
    pz_[a] = x[a].z();
    mx_[a] = m[a].x();
    my_[a] = m[a].y();
    mz_[a] = m[a].z();
  }
  const double rc2 = cutoff * cutoff;
  double* __restrict fx = fx_.data();
  double* __restrict fy = fy_.data();
  double* __restrict fz = fz_.data();
  double* __restrict tx = tx_.data();
  double* __restrict ty = ty_.data();
  double* __restrict tz = tz_.data();
  const double* __restrict px = px_.data();
  const double* __restrict py = py_.data();
  const double* __restrict pz = pz_.data();
  const double* __restrict mx = mx_.data();
  const double* __restrict my = my_.data();
  const double* __restrict mz = mz_.data();
  if (std::isinf(cutoff))
    pairs<false>(nm, rc2, px, py, pz, mx, my, mz, fx, fy, fz, tx, ty, tz);
  else
    pairs<true>(nm, rc2, px, py, pz, mx, my, mz, fx, fy, fz, tx, ty, tz);
  f.resize(static_cast<std::size_t>(nm));
  t.resize(static_cast<std::size_t>(nm));
  for (int a = 0; a < nm; ++a) {
    f[a] = Eigen::Vector3d(fx[a], fy[a], fz[a]);
    t[a] = Eigen::Vector3d(tx[a], ty[a], tz[a]);
  }
}

}  // namespace maic::dem
