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

void NeighbourSearch::find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad,
                           double extra, std::vector<std::int32_t>& pi,
                           std::vector<std::int32_t>& pj, std::vector<int>& begin, int nthreads) {
  const int n = static_cast<int>(x.size());
  begin.assign(static_cast<std::size_t>(n) + 1, 0);
  pi.clear();
  pj.clear();
  candidates_ = 0;
  if (n == 0) return;
  double rmin = rad[0], rmax = rad[0];
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
  for (int i = 0; i < n; ++i) {
    rmin = std::min(rmin, rad[i]);
    rmax = std::max(rmax, rad[i]);
    for (int d = 0; d < 3; ++d)
      if (std::isfinite(x[i][d])) {
        lo[d] = std::min(lo[d], x[i][d]);
        hi[d] = std::max(hi[d], x[i][d]);
      }
  }
  for (int d = 0; d < 3; ++d)
    if (!(hi[d] >= lo[d])) lo[d] = hi[d] = 0.0;
  small_.clear();
  big_.clear();
  double rsmall = 0.0;
  for (int i = 0; i < n; ++i) {
    if (rad[i] <= 2.0 * rmin) {
      small_.push_back(i);
      rsmall = std::max(rsmall, rad[i]);
    } else {
      big_.push_back(i);
    }
  }
  // cells no smaller than the range, and no more than ~2^21 per axis
  const double span = (hi - lo).maxCoeff();
  const double cmin = span / (kMaxCells - 4.0);
  fine_.build(x, rad, small_, std::max({2.0 * rsmall + extra, cmin, 1e-300}), lo);
  const bool two = !big_.empty();
  if (two) coarse_.build(x, rad, big_, std::max({2.0 * rmax + extra, cmin, 1e-300}), lo);

  int nth = std::max(1, nthreads);
  if (static_cast<int>(found_.size()) < nth) found_.resize(nth);
  for (auto& f : found_) f.clear();

  // one grid, half stencil: pairs within the grid's members
  auto scan_same = [&](const Grid& g, int e, std::vector<std::uint64_t>& out, std::size_t& cand) {
    const std::uint64_t k0 = g.key[e];
    const int i = g.id[e];
    const double xi = g.sx[e], yi = g.sy[e], zi = g.sz[e], ri = g.sr[e] + extra;
    auto test = [&](int f) {
      ++cand;
      const double dx = g.sx[f] - xi, dy = g.sy[f] - yi, dz = g.sz[f] - zi;
      const double rc = ri + g.sr[f];
      if (dx * dx + dy * dy + dz * dz < rc * rc) {
        const int j = g.id[f];
        const auto a = static_cast<std::uint64_t>(std::min(i, j)),
                   b = static_cast<std::uint64_t>(std::max(i, j));
        out.push_back((a << 32) | b);
      }
    };
    {  // own cell: the entries after e
      const std::uint32_t b = g.bucket(k0);
      for (int f = e + 1; f < g.start[b + 1]; ++f)
        if (g.key[f] == k0) test(f);
    }
    for (const Off& o : kHalf) {
      const std::uint64_t kk = shifted(k0, o.dx, o.dy, o.dz);
      const std::uint32_t b = g.bucket(kk);
      for (int f = g.start[b]; f < g.start[b + 1]; ++f)
        if (g.key[f] == kk) test(f);
    }
  };

  const int nsmall = static_cast<int>(small_.size()), nbig = static_cast<int>(big_.size());
  std::size_t cand_total = 0;
#pragma omp parallel num_threads(nth) reduction(+ : cand_total)
  {
    auto& out = found_[thread_id()];
    std::size_t cand = 0;
#pragma omp for schedule(static) nowait
    for (int e = 0; e < nsmall; ++e) {
      scan_same(fine_, e, out, cand);
      if (two) {  // small–big: the 27 coarse cells around the small sphere
        const int i = fine_.id[e];
        const double xi = fine_.sx[e], yi = fine_.sy[e], zi = fine_.sz[e], ri = fine_.sr[e] + extra;
        const std::uint64_t kc = coarse_.cell_key(x[i]);
        for (int dz = -1; dz <= 1; ++dz)
          for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx) {
              const std::uint64_t kk = shifted(kc, dx, dy, dz);
              const std::uint32_t b = coarse_.bucket(kk);
              for (int f = coarse_.start[b]; f < coarse_.start[b + 1]; ++f) {
                if (coarse_.key[f] != kk) continue;
                ++cand;
                const double ddx = coarse_.sx[f] - xi, ddy = coarse_.sy[f] - yi,
                             ddz = coarse_.sz[f] - zi;
                const double rc = ri + coarse_.sr[f];
                if (ddx * ddx + ddy * ddy + ddz * ddz < rc * rc) {
                  const int j = coarse_.id[f];
                  const auto a = static_cast<std::uint64_t>(std::min(i, j)),
                             bb = static_cast<std::uint64_t>(std::max(i, j));
                  out.push_back((a << 32) | bb);
                }
              }
            }
      }
    }
#pragma omp for schedule(static)
    for (int e = 0; e < nbig; ++e) scan_same(coarse_, e, out, cand);
    cand_total += cand;
  }
  candidates_ = cand_total;

  // CSR by first index (counting sort), then each segment sorted by the second index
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

}  // namespace maic::dem
