// The cluster-pair list of cluster_list.hpp: columns, the z-sort into clusters, the tile search.
#include "engine/cluster_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "engine/cluster_grid.hpp"
#include "engine/core.hpp"

namespace maic::md {

namespace {

// Filler slots sit on a diagonal far below every atom, 16 sigma apart: farther than any cutoff
// from each other and from real atoms, so the kernel's cutoff mask drops them.
constexpr double kFillerOrigin = -1.0e7, kFillerStep = 16.0;

// Open boxes: the number density of the occupied cells of edge 2 sigma, a lower bound of the
// solid's density (surface cells count whole), which only sets the column edge.
double open_density(const double* pos, int n) {
  std::vector<std::uint64_t> keys(n);
  for (int i = 0; i < n; ++i) {
    std::uint64_t k = 0;
    for (int d = 0; d < 3; ++d) {
      const double c = std::floor(pos[3 * i + d] / 2.0);
      k = (k << 21) |
          (static_cast<std::uint64_t>(std::clamp(c, -1.0e6, 1.0e6) + 1.0e6) & ((1u << 21) - 1));
    }
    keys[i] = k;
  }
  std::sort(keys.begin(), keys.end());
  const auto cells = std::unique(keys.begin(), keys.end()) - keys.begin();
  return n / (8.0 * static_cast<double>(std::max<std::ptrdiff_t>(1, cells)));
}

struct Member {  // an atom's place in the sort: column, then z, then id (a total order)
  std::uint64_t key;
  double z;
  int id;
  bool operator<(const Member& o) const {
    if (key != o.key) return key < o.key;
    if (z != o.z) return z < o.z;
    return id < o.id;
  }
};

}  // namespace

void ClusterList::build(const double* pos, int n, const Box& box, double rlist, int split,
                        int nthreads, TileTest test) {
  tile_test_ = test;
  Grid g;
  g.periodic = box.periodic;
  const double rho =
      box.periodic ? n / (box.length * box.length * box.length) : open_density(pos, n);
  g.a = std::clamp(std::cbrt(kSize / std::max(rho, 1e-12)), 1.0, 4.0);
  if (box.periodic) {
    g.L = box.length;
    g.m = std::max(1, static_cast<int>(std::floor(g.L / g.a)));
    g.a = g.L / g.m;
  } else {
    g.lo[0] = g.lo[1] = 0.0;
    if (n > 0) {
      g.lo[0] = pos[0], g.lo[1] = pos[1];
      for (int i = 1; i < n; ++i)
        g.lo[0] = std::min(g.lo[0], pos[3 * i]), g.lo[1] = std::min(g.lo[1], pos[3 * i + 1]);
    }
  }
  g.reach = static_cast<int>(std::ceil(rlist / g.a));
  // Each searched column must be one image of one column (shifts of -L, 0, +L only).
  if (box.periodic && g.reach > g.m)
    throw std::invalid_argument("md: the periodic box is too small for the cluster list");
  shifts_.fill(0.0);
  if (box.periodic)
    for (int s = 0; s < 27; ++s) {
      shifts_[3 * s] = (s % 3 - 1) * g.L;
      shifts_[3 * s + 1] = (s / 3 % 3 - 1) * g.L;
      shifts_[3 * s + 2] = (s / 9 - 1) * g.L;
    }
  sort_into_columns(pos, n, g, split);
  find_tiles(g, rlist, nthreads);
  split_ranges(nthreads);
}

void ClusterList::sort_into_columns(const double* pos, int n, const Grid& g, int split) {
  std::vector<Member> order(n);
  for (int i = 0; i < n; ++i)
    order[i] = {g.key(g.cell(pos[3 * i], 0), g.cell(pos[3 * i + 1], 1)), pos[3 * i + 2], i};
  std::sort(order.begin(), order.end());
  columns_.clear();
  perm_.clear();
  for (int a0 = 0; a0 < n;) {
    int a1 = a0;
    while (a1 < n && order[a1].key == order[a0].key) ++a1;
    const int cx = g.cell(pos[3 * order[a0].id], 0), cy = g.cell(pos[3 * order[a0].id + 1], 1);
    const int c0 = static_cast<int>(perm_.size()) / kSize;
    for (int k = a0; k < a1; ++k) perm_.push_back(order[k].id);
    while (perm_.size() % kSize) perm_.push_back(-1);
    columns_.push_back({order[a0].key, c0, static_cast<int>(perm_.size()) / kSize, cx, cy});
    a0 = a1;
  }
  nclusters_ = static_cast<int>(perm_.size()) / kSize;
  xq_.assign(12 * static_cast<std::size_t>(nclusters_), 0.0);
  side_.assign(perm_.size(), 0.0);
  bbox_.assign(6 * static_cast<std::size_t>(nclusters_), 0.0);
  col_of_.assign(nclusters_, 0);
  for (std::size_t c = 0; c < columns_.size(); ++c)
    for (int k = columns_[c].c0; k < columns_[c].c1; ++k) col_of_[k] = static_cast<int>(c);
  for (int s = 0; s < slots(); ++s) {
    const int at = perm_[s], c = s / kSize, p = s % kSize;
    for (int d = 0; d < 3; ++d)
      xq_[12 * c + 4 * d + p] = at >= 0 ? pos[3 * at + d] : kFillerOrigin - kFillerStep * s;
    side_[s] = at >= split ? 1.0 : 0.0;
  }
  for (int c = 0; c < nclusters_; ++c) {
    double* b = &bbox_[6 * c];
    for (int d = 0; d < 3; ++d) b[d] = b[3 + d] = xq_[12 * c + 4 * d];  // slot 0 is never a filler
    for (int p = 1; p < kSize; ++p)
      if (perm_[kSize * c + p] >= 0)
        for (int d = 0; d < 3; ++d) {
          b[d] = std::min(b[d], xq_[12 * c + 4 * d + p]);
          b[3 + d] = std::max(b[3 + d], xq_[12 * c + 4 * d + p]);
        }
  }
}

void ClusterList::gather(const double* pos, int nthreads) {
  const int ns = slots();
  double* xq = xq_.data();
  const int* perm = perm_.data();
#pragma omp parallel for num_threads(nthreads) schedule(static)
  for (int s = 0; s < ns; ++s) {
    const int at = perm[s];
    if (at < 0) continue;
    const int c = s / kSize, p = s % kSize;
    xq[12 * c + p] = pos[3 * at];
    xq[12 * c + 4 + p] = pos[3 * at + 1];
    xq[12 * c + 8 + p] = pos[3 * at + 2];
  }
}

}  // namespace maic::md
