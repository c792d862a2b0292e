#include "engine/dipole_pairs.hpp"

#include <cmath>

namespace maic::dem {

namespace {

// The pairs (a, b) for b in (a, nm) into slots s0 + (b - a - 1) (all pairs, no cutoff: the
// default). The loop is branch-free, so that GCC vectorises it (with -fno-math-errno for the
// square root; see plugins/dem/CMakeLists.txt).
struct Row {
  const double *px, *py, *pz, *mx, *my, *mz;
  double *gx, *gy, *gz, *ax, *ay, *az, *bx, *by, *bz;
};

// The formulas of the header for one pair: r = x_a - x_b, ir2 = 1/r^2, c = mu0/(4 pi r^3) (0
// beyond a cutoff), m_a = (ma, mb, mc), m_b = (nx, ny, nz). Force on a; torques on a and b.
struct Terms {
  double gx, gy, gz, ax, ay, az, bx, by, bz;
};
[[gnu::always_inline]] inline Terms pair_terms(double rx, double ry, double rz, double ir2,
                                               double c, double ma, double mb, double mc, double nx,
                                               double ny, double nz) {
  const double da = ma * rx + mb * ry + mc * rz;  // m_a . r
  const double db = nx * rx + ny * ry + nz * rz;  // m_b . r
  const double mm = ma * nx + mb * ny + mc * nz;
  const double cf = 3.0 * c * ir2, cr = mm - 5.0 * da * db * ir2;
  // m_a x m_b, m_a x r, m_b x r
  const double qx = mb * nz - mc * ny, qy = mc * nx - ma * nz, qz = ma * ny - mb * nx;
  const double ux = mb * rz - mc * ry, uy = mc * rx - ma * rz, uz = ma * ry - mb * rx;
  const double vx = ny * rz - nz * ry, vy = nz * rx - nx * rz, vz = nx * ry - ny * rx;
  const double sa = 3.0 * db * ir2, sb = 3.0 * da * ir2;
  return {cf * (da * nx + db * ma + cr * rx),
          cf * (da * ny + db * mb + cr * ry),
          cf * (da * nz + db * mc + cr * rz),
          c * (sa * ux - qx),
          c * (sa * uy - qy),
          c * (sa * uz - qz),
          c * (sb * vx + qx),
          c * (sb * vy + qy),
          c * (sb * vz + qz)};
}

constexpr double kK = kMu0 / (4.0 * 3.14159265358979323846);  // mu0 / (4 pi)

// Compiled for AVX2 and for the default x86-64, picked at load time (no -march flag): 4 or 2
// pairs per instruction, each lane the scalar operations (no FMA: the avx2 target has none).
__attribute__((target_clones("avx2", "default"))) void row_pairs(const Row& w, int a, int nm) {
  const double* __restrict px = w.px;
  const double* __restrict py = w.py;
  const double* __restrict pz = w.pz;
  const double* __restrict mx = w.mx;
  const double* __restrict my = w.my;
  const double* __restrict mz = w.mz;
  double* __restrict gx = w.gx;
  double* __restrict gy = w.gy;
  double* __restrict gz = w.gz;
  double* __restrict tax = w.ax;
  double* __restrict tay = w.ay;
  double* __restrict taz = w.az;
  double* __restrict tbx = w.bx;
  double* __restrict tby = w.by;
  double* __restrict tbz = w.bz;
  const double xa = px[a], ya = py[a], za = pz[a], ma = mx[a], mb = my[a], mc = mz[a];
  const int base = -(a + 1);  // slot of b is b + base (row pointers start at the row's slot 0)
#pragma omp simd
  for (int b = a + 1; b < nm; ++b) {
    const double rx = xa - px[b], ry = ya - py[b], rz = za - pz[b];
    const double r2 = rx * rx + ry * ry + rz * rz;
    const double ir2 = 1.0 / r2;
    const double c = kK * ir2 * std::sqrt(ir2);
    const Terms t = pair_terms(rx, ry, rz, ir2, c, ma, mb, mc, mx[b], my[b], mz[b]);
    const int s = b + base;
    gx[s] = t.gx;
    gy[s] = t.gy;
    gz[s] = t.gz;
    tax[s] = t.ax;
    tay[s] = t.ay;
    taz[s] = t.az;
    tbx[s] = t.bx;
    tby[s] = t.by;
    tbz[s] = t.bz;
  }
}

// The listed pairs (a, lb[s]) for s in [s0, s1): the terms of row_pairs<true>, gathered.
__attribute__((target_clones("avx2", "default"))) void list_pairs(const Row& w, int a,
                                                                  const std::int32_t* lb,
                                                                  std::size_t s0, std::size_t s1,
                                                                  double rc2) {
  const double xa = w.px[a], ya = w.py[a], za = w.pz[a];
  const double ma = w.mx[a], mb = w.my[a], mc = w.mz[a];
#pragma omp simd
  for (std::size_t s = s0; s < s1; ++s) {
    const int b = lb[s];
    const double rx = xa - w.px[b], ry = ya - w.py[b], rz = za - w.pz[b];
    const double r2 = rx * rx + ry * ry + rz * rz;
    const double ir2 = 1.0 / r2;
    double c = kK * ir2 * std::sqrt(ir2);
    c = r2 < rc2 ? c : 0.0;
    const Terms t = pair_terms(rx, ry, rz, ir2, c, ma, mb, mc, w.mx[b], w.my[b], w.mz[b]);
    w.gx[s] = t.gx;
    w.gy[s] = t.gy;
    w.gz[s] = t.gz;
    w.ax[s] = t.ax;
    w.ay[s] = t.ay;
    w.az[s] = t.az;
    w.bx[s] = t.bx;
    w.by[s] = t.by;
    w.bz[s] = t.bz;
  }
}

}  // namespace

void DipolePairs::resize_slots(std::size_t np) {
  for (auto* v : {&gx_, &gy_, &gz_, &ax_, &ay_, &az_, &bx_, &by_, &bz_}) v->resize(np);
}

void DipolePairs::resize(int nm, double cutoff) {
  nm_ = nm;
  cut_ = !std::isinf(cutoff);
  rc_ = cutoff;
  rc2_ = cutoff * cutoff;
  listed_ = false;
  for (auto* v : {&px_, &py_, &pz_, &mx_, &my_, &mz_}) v->resize(static_cast<std::size_t>(nm));
  if (!cut_) resize_slots(offset(nm));
}

void DipolePairs::build_list(double extra) {
  if (!cut_) return;
  const auto n = static_cast<std::size_t>(nm_);
  lx_.resize(n);
  lr_.assign(n, 0.0);  // points: the pairs closer than rc + extra
  for (std::size_t a = 0; a < n; ++a) lx_[a] = Eigen::Vector3d(px_[a], py_[a], pz_[a]);
  search_.find(lx_, lr_, rc_ + extra, la_, lb_, lbegin_, 1);
  // incoming slots per magnet, b ascending (the list is sorted by (a, b)): a counting sort
  ibegin_.assign(n + 1, 0);
  for (std::int32_t b : lb_) ++ibegin_[static_cast<std::size_t>(b) + 1];
  for (std::size_t a = 0; a < n; ++a) ibegin_[a + 1] += ibegin_[a];
  in_.resize(lb_.size());
  fill_.assign(ibegin_.begin(), ibegin_.end() - 1);
  for (std::size_t s = 0; s < lb_.size(); ++s)
    in_[static_cast<std::size_t>(fill_[static_cast<std::size_t>(lb_[s])]++)] = s;
  resize_slots(lb_.size());
  listed_ = true;
}

std::size_t DipolePairs::pairs() const {
  return cut_ ? lb_.size() : offset(nm_);
}

void DipolePairs::set(int a, const Eigen::Vector3d& x, const Eigen::Vector3d& m) {
  px_[a] = x.x();
  py_[a] = x.y();
  pz_[a] = x.z();
  mx_[a] = m.x();
  my_[a] = m.y();
  mz_[a] = m.z();
}

void DipolePairs::row(int a) {
  if (cut_) {
    const Row w{px_.data(), py_.data(), pz_.data(), mx_.data(), my_.data(),
                mz_.data(), gx_.data(), gy_.data(), gz_.data(), ax_.data(),
                ay_.data(), az_.data(), bx_.data(), by_.data(), bz_.data()};
    list_pairs(w, a, lb_.data(), static_cast<std::size_t>(lbegin_[a]),
               static_cast<std::size_t>(lbegin_[a + 1]), rc2_);
    return;
  }
  const std::size_t s0 = offset(a);
  const Row w{px_.data(),      py_.data(),      pz_.data(),      mx_.data(),      my_.data(),
              mz_.data(),      gx_.data() + s0, gy_.data() + s0, gz_.data() + s0, ax_.data() + s0,
              ay_.data() + s0, az_.data() + s0, bx_.data() + s0, by_.data() + s0, bz_.data() + s0};
  row_pairs(w, a, nm_);
}

void DipolePairs::sum(int a, Eigen::Vector3d& f, Eigen::Vector3d& t) const {
  double fx = 0.0, fy = 0.0, fz = 0.0, tx = 0.0, ty = 0.0, tz = 0.0;
  auto second = [&](std::size_t s) {  // pair (b, a): a receives -F and the torque on b
    fx -= gx_[s];
    fy -= gy_[s];
    fz -= gz_[s];
    tx += bx_[s];
    ty += by_[s];
    tz += bz_[s];
  };
  auto first = [&](std::size_t s) {  // pair (a, b)
    fx += gx_[s];
    fy += gy_[s];
    fz += gz_[s];
    tx += ax_[s];
    ty += ay_[s];
    tz += az_[s];
  };
  // b ascending, the pairs with b < a first: the same order with or without a cutoff list
  if (cut_) {
    for (int k = ibegin_[a]; k < ibegin_[a + 1]; ++k) second(in_[static_cast<std::size_t>(k)]);
    for (auto s = static_cast<std::size_t>(lbegin_[a]);
         s < static_cast<std::size_t>(lbegin_[a + 1]); ++s)
      first(s);
  } else {
    for (int b = 0; b < a; ++b) second(offset(b) + static_cast<std::size_t>(a - b - 1));
    const std::size_t s0 = offset(a);
    for (std::size_t s = s0; s < s0 + static_cast<std::size_t>(nm_ - a - 1); ++s) first(s);
  }
  f = Eigen::Vector3d(fx, fy, fz);
  t = Eigen::Vector3d(tx, ty, tz);
}

void DipolePairs::compute(const std::vector<Eigen::Vector3d>& x,
                          const std::vector<Eigen::Vector3d>& m, double cutoff,
                          std::vector<Eigen::Vector3d>& f, std::vector<Eigen::Vector3d>& t) {
  const int nm = static_cast<int>(x.size());
  resize(nm, cutoff);
  for (int a = 0; a < nm; ++a) set(a, x[a], m[a]);
  build_list(0.0);
  for (int a = 0; a < nm; ++a) row(a);
  f.resize(static_cast<std::size_t>(nm));
  t.resize(static_cast<std::size_t>(nm));
  for (int a = 0; a < nm; ++a) sum(a, f[a], t[a]);
}

}  // namespace maic::dem
