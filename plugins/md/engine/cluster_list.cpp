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

}  // namespace

void ClusterList::build(const double* pos, int n, const Box& box, double rlist, int split,
                        int nthreads, TileTest test, EntryPrune prune) {
  tile_test_ = test;
  entry_prune_ = prune;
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
  sort_into_columns(pos, n, g, split, nthreads);
  find_tiles(g, rlist, nthreads);
}

// The steps are parallel where they are O(n) (keys, per-column sorts, packing) and serial only
// for the counting sort, which keeps the atoms of a column in id order before the z-sort.
void ClusterList::sort_into_columns(const double* pos, int n, const Grid& g, int split,
                                    int nthreads) {
  std::vector<std::uint64_t> key(n);
#pragma omp parallel for num_threads(nthreads) schedule(static)
  for (int i = 0; i < n; ++i) key[i] = g.key(g.cell(pos[3 * i], 0), g.cell(pos[3 * i + 1], 1));
  // the occupied columns in key order, and each atom's column
  std::vector<std::uint64_t> keys;
  std::vector<int> col(n);
  if (g.periodic) {
    std::vector<int> index(static_cast<std::size_t>(g.m) * g.m, -1);
    for (int i = 0; i < n; ++i) index[key[i]] = 0;
    for (std::size_t k = 0; k < index.size(); ++k)
      if (index[k] == 0) index[k] = static_cast<int>(keys.size()), keys.push_back(k);
    for (int i = 0; i < n; ++i) col[i] = index[key[i]];
  } else {
    keys = key;
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
#pragma omp parallel for num_threads(nthreads) schedule(static)
    for (int i = 0; i < n; ++i)
      col[i] = static_cast<int>(std::lower_bound(keys.begin(), keys.end(), key[i]) - keys.begin());
  }
  const int nc = static_cast<int>(keys.size());
  std::vector<int> count(nc, 0);
  for (int i = 0; i < n; ++i) ++count[col[i]];
  columns_.resize(nc);
  int c0 = 0;
  for (int c = 0; c < nc; ++c) {
    const std::uint64_t k = keys[c];
    const int cx = g.periodic ? static_cast<int>(k % g.m) : static_cast<int>(k & 0xffffffffu);
    const int cy = g.periodic ? static_cast<int>(k / g.m) : static_cast<int>(k >> 32);
    const int c1 = c0 + (count[c] + kSize - 1) / kSize;
    columns_[c] = {k, c0, c1, cx, cy};
    c0 = c1;
  }
  nclusters_ = c0;
  perm_.assign(static_cast<std::size_t>(kSize) * nclusters_, -1);
  std::fill(count.begin(), count.end(), 0);
  for (int i = 0; i < n; ++i) perm_[kSize * columns_[col[i]].c0 + count[col[i]]++] = i;
  xq_.resize(12 * static_cast<std::size_t>(nclusters_));
  side_.resize(perm_.size());
  bbox_.resize(6 * static_cast<std::size_t>(nclusters_));
  col_of_.resize(nclusters_);
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 16)
  for (int c = 0; c < nc; ++c) {
    int* first = perm_.data() + kSize * columns_[c].c0;
    std::sort(first, first + count[c], [pos](int a, int b) {
      return pos[3 * a + 2] != pos[3 * b + 2] ? pos[3 * a + 2] < pos[3 * b + 2] : a < b;
    });
    pack_column(pos, c, split);
  }
}

// The packed coordinates, sides and bounding boxes of column c's clusters.
void ClusterList::pack_column(const double* pos, int col, int split) {
  for (int c = columns_[col].c0; c < columns_[col].c1; ++c) {
    col_of_[c] = col;
    for (int p = 0; p < kSize; ++p) {
      const int s = kSize * c + p, at = perm_[s];
      for (int d = 0; d < 3; ++d)
        xq_[12 * c + 4 * d + p] = at >= 0 ? pos[3 * at + d] : kFillerOrigin - kFillerStep * s;
      side_[s] = at >= split ? 1.0 : 0.0;
    }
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
#pragma omp parallel for num_threads(nthreads) schedule(static)
  for (int s = 0; s < ns; ++s) gather_slot(pos, s);
}

}  // namespace maic::md
