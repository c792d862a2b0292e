#include "engine/neighbour_search.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::dem {

namespace {

// Cell coordinates are packed 21 bits each, offset by 1 so that the -1 neighbour stays >= 0.
constexpr int kBits = 21;
constexpr double kMaxCells = static_cast<double>((1 << kBits) - 4);
constexpr std::uint64_t kY = std::uint64_t{1} << kBits, kZ = std::uint64_t{1} << (2 * kBits);

// Offsets of the 13 "forward" neighbour cells (half of the 26): each unordered pair of distinct
// cells is visited from exactly one side.
struct Off {
  int dx, dy, dz;
};
constexpr Off kHalf[13] = {{1, 0, 0},  {-1, 1, 0}, {0, 1, 0},  {1, 1, 0}, {-1, -1, 1},
                           {0, -1, 1}, {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1},
                           {-1, 1, 1}, {0, 1, 1},  {1, 1, 1}};

std::uint64_t shifted(std::uint64_t key, int dx, int dy, int dz) {
  return key + static_cast<std::uint64_t>(static_cast<std::int64_t>(dz)) * kZ +
         static_cast<std::uint64_t>(static_cast<std::int64_t>(dy)) * kY +
         static_cast<std::uint64_t>(static_cast<std::int64_t>(dx));
}

int thread_id() {
#ifdef _OPENMP
  return omp_get_thread_num();
#else
  return 0;
#endif
}

}  // namespace

std::uint64_t NeighbourSearch::Grid::cell_key(const Eigen::Vector3d& p) const {
  std::uint64_t c[3];
  for (int d = 0; d < 3; ++d) {
    double v = std::floor((p[d] - lo[d]) * inv) + 1.0;
    if (!(v >= 1.0)) v = 1.0;  // also catches NaN (the integrator reports it after the step)
    if (v > kMaxCells) v = kMaxCells;
    c[d] = static_cast<std::uint64_t>(v);
  }
  return c[2] * kZ + c[1] * kY + c[0];
}

void NeighbourSearch::Grid::build(const std::vector<Eigen::Vector3d>& x,
                                  const std::vector<double>& rad, const std::vector<int>& members,
                                  double cell, const Eigen::Vector3d& origin) {
  const int m = static_cast<int>(members.size());
  lo = origin;
  cs = cell;
  inv = 1.0 / cs;
  // 2m..4m buckets (a power of two): short chains, O(m) memory
  const std::uint32_t nb = std::bit_ceil(static_cast<std::uint32_t>(std::max(2 * m, 16)));
  shift = 64 - std::countr_zero(nb);
  start.assign(nb + 1, 0);
  pkey.resize(m);
  for (int k = 0; k < m; ++k) {
    pkey[k] = cell_key(x[members[k]]);
    ++start[bucket(pkey[k]) + 1];
  }
  for (std::uint32_t b = 0; b < nb; ++b) start[b + 1] += start[b];
  key.resize(m);
  id.resize(m);
  sx.resize(m);
  sy.resize(m);
  sz.resize(m);
  sr.resize(m);
  fill.assign(start.begin(), start.end() - 1);
  for (int k = 0; k < m; ++k) {  // stable counting sort: member order within a bucket
    const int e = fill[bucket(pkey[k])]++;
    const int i = members[k];
    key[e] = pkey[k];
    id[e] = i;
    sx[e] = x[i].x();
    sy[e] = x[i].y();
    sz[e] = x[i].z();
    sr[e] = rad[i];
  }
}

// Pairs within the grid's members, half stencil: entry e's own cell after e, and the 13 forward
// cells. (Inlined into the scan: it runs for every member at every rebuild.)
[[gnu::always_inline]] inline void NeighbourSearch::Grid::scan_same(int e, double extra,
                                                                    std::vector<std::uint64_t>& out,
                                                                    std::size_t& cand) const {
  const std::uint64_t k0 = key[e];
  const int i = id[e];
  const double xi = sx[e], yi = sy[e], zi = sz[e], ri = sr[e] + extra;
  auto test = [&](int f) {
    ++cand;
    const double dx = sx[f] - xi, dy = sy[f] - yi, dz = sz[f] - zi;
    const double rc = ri + sr[f];
    if (dx * dx + dy * dy + dz * dz < rc * rc) {
      const int j = id[f];
      const auto a = static_cast<std::uint64_t>(std::min(i, j)),
                 b = static_cast<std::uint64_t>(std::max(i, j));
      out.push_back((a << 32) | b);
    }
  };
  {  // own cell: the entries after e
    const std::uint32_t b = bucket(k0);
    for (int f = e + 1; f < start[b + 1]; ++f)
      if (key[f] == k0) test(f);
  }
  for (const Off& o : kHalf) {
    const std::uint64_t kk = shifted(k0, o.dx, o.dy, o.dz);
    const std::uint32_t b = bucket(kk);
    for (int f = start[b]; f < start[b + 1]; ++f)
      if (key[f] == kk) test(f);
  }
}

// Pairs of particle i (centre xi, yi, zi, radius plus extra ri, at p) with this grid's members
// in the 27 cells around p: a small sphere against the coarse grid of the big ones.
[[gnu::always_inline]] inline void NeighbourSearch::Grid::scan_around(
    int i, const Eigen::Vector3d& p, double xi, double yi, double zi, double ri,
    std::vector<std::uint64_t>& out, std::size_t& cand) const {
  const std::uint64_t kc = cell_key(p);
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const std::uint64_t kk = shifted(kc, dx, dy, dz);
        const std::uint32_t b = bucket(kk);
        for (int f = start[b]; f < start[b + 1]; ++f) {
          if (key[f] != kk) continue;
          ++cand;
          const double ddx = sx[f] - xi, ddy = sy[f] - yi, ddz = sz[f] - zi;
          const double rc = ri + sr[f];
          if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) {
            const int j = id[f];
            const auto a = static_cast<std::uint64_t>(std::min(i, j)),
                       bb = static_cast<std::uint64_t>(std::max(i, j));
            out.push_back((a << 32) | bb);
          }
        }
      }
}

// The bounding box of the finite coordinates (a degenerate axis: [0, 0]) and the radius range.
NeighbourSearch::Extent NeighbourSearch::extent(const std::vector<Eigen::Vector3d>& x,
                                                const std::vector<double>& rad) {
  const int n = static_cast<int>(x.size());
  Extent b{Eigen::Vector3d::Constant(1e300), Eigen::Vector3d::Constant(-1e300), rad[0], rad[0]};
  for (int i = 0; i < n; ++i) {
    b.rmin = std::min(b.rmin, rad[i]);
    b.rmax = std::max(b.rmax, rad[i]);
    for (int d = 0; d < 3; ++d)
      if (std::isfinite(x[i][d])) {
        b.lo[d] = std::min(b.lo[d], x[i][d]);
        b.hi[d] = std::max(b.hi[d], x[i][d]);
      }
  }
  for (int d = 0; d < 3; ++d)
    if (!(b.hi[d] >= b.lo[d])) b.lo[d] = b.hi[d] = 0.0;
  return b;
}

// small_ (R <= 2 R_min) and big_ (the rest), each binned in its grid.
void NeighbourSearch::build_grids(const std::vector<Eigen::Vector3d>& x,
                                  const std::vector<double>& rad, double extra, const Extent& b) {
  const int n = static_cast<int>(x.size());
  small_.clear();
  big_.clear();
  double rsmall = 0.0;
  for (int i = 0; i < n; ++i) {
    if (rad[i] <= 2.0 * b.rmin) {
      small_.push_back(i);
      rsmall = std::max(rsmall, rad[i]);
    } else {
      big_.push_back(i);
    }
  }
  // cells no smaller than the range, and no more than ~2^21 per axis
  const double span = (b.hi - b.lo).maxCoeff();
  const double cmin = span / (kMaxCells - 4.0);
  fine_.build(x, rad, small_, std::max({2.0 * rsmall + extra, cmin, 1e-300}), b.lo);
  if (!big_.empty())
    coarse_.build(x, rad, big_, std::max({2.0 * b.rmax + extra, cmin, 1e-300}), b.lo);
}

// The pairs in range, per thread into found_ (each thread its static share of the grids'
// entries); returns the number of candidates tested.
std::size_t NeighbourSearch::scan(const std::vector<Eigen::Vector3d>& x, double extra, int nth) {
  if (static_cast<int>(found_.size()) < nth) found_.resize(nth);
  for (auto& f : found_) f.clear();
  const bool two = !big_.empty();
  const int nsmall = static_cast<int>(small_.size()), nbig = static_cast<int>(big_.size());
  std::size_t cand_total = 0;
#pragma omp parallel num_threads(nth) reduction(+ : cand_total)
  {
    auto& out = found_[thread_id()];
    std::size_t cand = 0;
#pragma omp for schedule(static) nowait
    for (int e = 0; e < nsmall; ++e) {
      fine_.scan_same(e, extra, out, cand);
      if (two) {  // small–big: the 27 coarse cells around the small sphere
        const int i = fine_.id[e];
        coarse_.scan_around(i, x[i], fine_.sx[e], fine_.sy[e], fine_.sz[e], fine_.sr[e] + extra,
                            out, cand);
      }
    }
#pragma omp for schedule(static)
    for (int e = 0; e < nbig; ++e) coarse_.scan_same(e, extra, out, cand);
    cand_total += cand;
  }
  return cand_total;
}

// CSR by first index (counting sort), then each segment sorted by the second index.
void NeighbourSearch::collect(int n, int nth, std::vector<std::int32_t>& pi,
                              std::vector<std::int32_t>& pj, std::vector<int>& begin) {
  for (int t = 0; t < nth; ++t)
    for (std::uint64_t k : found_[t]) ++begin[(k >> 32) + 1];
  for (int i = 0; i < n; ++i) begin[i + 1] += begin[i];
  const std::size_t np = static_cast<std::size_t>(begin[n]);
  pi.resize(np);
  pj.resize(np);
  fill_.assign(begin.begin(), begin.end() - 1);
  for (int t = 0; t < nth; ++t)
    for (std::uint64_t k : found_[t]) {
      const int i = static_cast<int>(k >> 32);
      const int s = fill_[i]++;
      pi[s] = i;
      pj[s] = static_cast<std::int32_t>(k & 0xffffffffu);
    }
  for (int i = 0; i < n; ++i)
    if (begin[i + 1] - begin[i] > 1) std::sort(pj.begin() + begin[i], pj.begin() + begin[i + 1]);
}

void NeighbourSearch::find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad,
                           double extra, std::vector<std::int32_t>& pi,
                           std::vector<std::int32_t>& pj, std::vector<int>& begin, int nthreads) {
  const int n = static_cast<int>(x.size());
  begin.assign(static_cast<std::size_t>(n) + 1, 0);
  pi.clear();
  pj.clear();
  candidates_ = 0;
  if (n == 0) return;
  build_grids(x, rad, extra, extent(x, rad));
  const int nth = std::max(1, nthreads);
  candidates_ = scan(x, extra, nth);
  collect(n, nth, pi, pj, begin);
}

}  // namespace maic::dem
