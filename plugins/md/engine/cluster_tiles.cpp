// The tile search of cluster_list.hpp: for each i-cluster, the columns within rlist in x-y,
// in each the contiguous run of clusters whose z-range is within rlist (a column's clusters
// are sorted on z, so their bounding boxes' z-bounds increase), kept when the bounding boxes
// are closer than rlist and at least one atom pair is (GROMACS's CPU list rule).
#include <algorithm>
#include <cmath>

#include "engine/cluster_grid.hpp"
#include "engine/cluster_list.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace maic::md {

namespace {

constexpr int kZeroShift = 13;  // the shift code of (0, 0, 0)

struct Candidate {  // a j-cluster under a shift, before the grouping into entries
  int code, cj;
  bool operator<(const Candidate& o) const { return code != o.code ? code < o.code : cj < o.cj; }
};

// The gap between [lo, hi] and [lo2, hi2] along one axis (0 where they overlap).
double gap(double lo, double hi, double lo2, double hi2) {
  return std::max(0.0, std::max(lo2 - hi, lo - hi2));
}

}  // namespace

void ClusterList::find_tiles_of(int ci, const Grid& g, double rlist, std::vector<ClusterEntry>& out,
                                std::vector<int>& jout) const {
  thread_local std::vector<Candidate> cand;
  cand.clear();
  const double rl2 = rlist * rlist;
  const double* bi = &bbox_[6 * ci];
  const Column& home = columns_[col_of_[ci]];
  for (int dy = -g.reach; dy <= g.reach; ++dy)
    for (int dx = -g.reach; dx <= g.reach; ++dx) {
      int cx = home.cx + dx, cy = home.cy + dy, sx = 0, sy = 0;
      if (g.periodic) {
        sx = cx < 0 ? -1 : (cx >= g.m ? 1 : 0);
        sy = cy < 0 ? -1 : (cy >= g.m ? 1 : 0);
        cx -= sx * g.m, cy -= sy * g.m;
      } else if (cx < 0 || cy < 0) {
        continue;
      }
      const int col = g.periodic ? dense_col_[static_cast<std::size_t>(cy) * g.m + cx]
                                 : find_column(g.key(cx, cy));
      // Columns are numbered in cluster order: one before ci's holds only the other half.
      if (col < 0 || columns_[col].c1 <= ci) continue;
      const double Sx = sx * g.L, Sy = sy * g.L;
      const double x0 = g.lo[0] + cx * g.a + Sx, y0 = g.lo[1] + cy * g.a + Sy;
      const double gx = gap(bi[0], bi[3], x0, x0 + g.a), gy = gap(bi[1], bi[4], y0, y0 + g.a);
      if (gx * gx + gy * gy >= rl2) continue;
      const Column& c = columns_[col];
      for (int sz = g.periodic ? -1 : 0; sz <= (g.periodic ? 1 : 0); ++sz) {
        const double Sz = sz * g.L, zl = bi[2] - rlist - Sz, zh = bi[5] + rlist - Sz;
        if (g.periodic && (zh < 0.0 || zl >= g.L)) continue;
        const int code = (sx + 1) + 3 * (sy + 1) + 9 * (sz + 1);
        const double s[3] = {Sx, Sy, Sz};
        int k = first_reaching(c, zl);
        for (; k < c.c1 && bbox_[6 * k + 2] <= zh; ++k) {
          if (k < ci || (k == ci && code < kZeroShift)) continue;  // the other half
          const double* bj = &bbox_[6 * k];
          double d2 = 0.0;
          for (int d = 0; d < 3; ++d) {
            const double e = gap(bi[d], bi[3 + d], bj[d] + s[d], bj[3 + d] + s[d]);
            d2 += e * e;
          }
          if (d2 >= rl2) continue;
          if (!tile_test_(xq_.data(), ci, k, s, rl2)) continue;
          cand.push_back({code, k});
        }
      }
    }
  std::sort(cand.begin(), cand.end());
  for (std::size_t a = 0; a < cand.size();) {
    std::size_t b = a;
    while (b < cand.size() && cand[b].code == cand[a].code) jout.push_back(cand[b++].cj);
    const int j1 = static_cast<int>(jout.size()), j0 = j1 - static_cast<int>(b - a);
    out.push_back({ci, cand[a].code, j0, j1, cand[a].code == kZeroShift && cand[a].cj == ci});
    a = b;
  }
}

// The first cluster of column c whose z-range reaches zl (its top >= zl), by a binary search
// without branches (the tops increase along a column; the outcome of each halving is
// unpredictable, so a conditional move beats a jump).
int ClusterList::first_reaching(const Column& c, double zl) const {
  int base = c.c0, n = c.c1 - c.c0;
  while (n > 1) {
    const int half = n / 2;
    base = bbox_[6 * (base + half) + 5] < zl ? base + half : base;
    n -= half;
  }
  return base + (bbox_[6 * base + 5] < zl ? 1 : 0);
}

int ClusterList::find_column(std::uint64_t key) const {
  const auto it = std::lower_bound(columns_.begin(), columns_.end(), key,
                                   [](const Column& c, std::uint64_t k) { return c.key < k; });
  return it != columns_.end() && it->key == key ? static_cast<int>(it - columns_.begin()) : -1;
}

// The i-clusters in contiguous parts, each searched into a scratch of its own and joined in
// order, so the list does not depend on the thread count. With threads, kPartsPerThread parts
// each, taken dynamically: the search's cost per cluster varies (a surface cluster has fewer
// tiles; on the 2 x 1004 deck equal halves left one thread waiting for a third of the search).
void ClusterList::find_tiles(const Grid& g, double rlist, int nthreads) {
  constexpr int kPartsPerThread = 8;
  if (g.periodic) {
    dense_col_.assign(static_cast<std::size_t>(g.m) * g.m, -1);
    for (std::size_t c = 0; c < columns_.size(); ++c)
      dense_col_[columns_[c].key] = static_cast<int>(c);
  }
  const int nranges = std::max(1, nthreads);
  nthreads = std::max(1, std::min(nthreads, nclusters_));
  const int np = nthreads == 1 ? 1 : std::min(nclusters_, kPartsPerThread * nthreads);
  std::vector<TileScratch>& part = scratch(np);
#pragma omp parallel for num_threads(nthreads) schedule(dynamic, 1)
  for (int p = 0; p < np; ++p) {
    const int c0 = static_cast<int>(static_cast<long>(nclusters_) * p / np);
    const int c1 = static_cast<int>(static_cast<long>(nclusters_) * (p + 1) / np);
    for (int ci = c0; ci < c1; ++ci) find_tiles_of(ci, g, rlist, part[p].entries, part[p].jc);
  }
  join(part, outer_entries_, outer_jc_, nthreads);
  split_by_cost(outer_entries_, outer_jc_.size(), nranges, outer_ranges_);
}

std::vector<ClusterList::TileScratch>& ClusterList::scratch(int n) {
  part_.resize(n);
  for (TileScratch& p : part_) {
    p.entries.clear();
    p.jc.clear();
  }
  return part_;
}

// The parts' entries and j-clusters one after the other, in part order; the parts copied by
// nthreads threads (a serial copy was a tenth of a two-thread prune).
void ClusterList::join(const std::vector<TileScratch>& part, std::vector<ClusterEntry>& entries,
                       std::vector<int>& jc, int nthreads) {
  const int np = static_cast<int>(part.size());
  std::vector<std::size_t> eo(np + 1, 0), jo(np + 1, 0);
  for (int p = 0; p < np; ++p) {
    eo[p + 1] = eo[p] + part[p].entries.size();
    jo[p + 1] = jo[p] + part[p].jc.size();
  }
  entries.resize(eo[np]);
  jc.resize(jo[np]);
#pragma omp parallel for num_threads(std::max(1, std::min(nthreads, np))) schedule(static)
  for (int p = 0; p < np; ++p) {
    const int off = static_cast<int>(jo[p]);
    ClusterEntry* out = entries.data() + eo[p];
    for (ClusterEntry e : part[p].entries) {
      e.j0 += off, e.j1 += off;
      *out++ = e;
    }
    std::copy(part[p].jc.begin(), part[p].jc.end(), jc.begin() + jo[p]);
  }
}

// Each thread prunes a range of outer entries of about equal cost (outer_ranges_, set at the
// search; an entry stays when a tile does; its self tile always does, and stays first), joined
// in order as the search's parts are: the inner list does not depend on the thread count.
void ClusterList::prune(double rlist_in, int nthreads) {
  const double rl2 = rlist_in * rlist_in;
  const int nranges = std::max(1, nthreads);
  if (static_cast<int>(outer_ranges_.size()) != nranges + 1)
    split_by_cost(outer_entries_, outer_jc_.size(), nranges, outer_ranges_);
  std::vector<TileScratch>& part = scratch(nranges);
#pragma omp parallel for num_threads(nranges) schedule(static, 1)
  for (int t = 0; t < nranges; ++t) {
    TileScratch& out = part[t];
    for (int e = outer_ranges_[t]; e < outer_ranges_[t + 1]; ++e) {
      ClusterEntry en = outer_entries_[e];
      const double* s = shift(en.shift);
      const int j0 = static_cast<int>(out.jc.size());
      out.jc.resize(j0 + en.j1 - en.j0);
      const int kept = entry_prune_(xq_.data(), en.ci, outer_jc_.data() + en.j0, en.j1 - en.j0, s,
                                    rl2, out.jc.data() + j0);
      out.jc.resize(j0 + kept);
      en.j0 = j0;
      en.j1 = j0 + kept;
      if (en.j1 > en.j0) out.entries.push_back(en);
    }
  }
  join(part, entries_, jc_, nranges);
  split_by_cost(entries_, jc_.size(), nranges, ranges_);
  mark_touched(nranges);
}

void ClusterList::mark_touched(int nranges) {
  touched_.resize(nranges);
  const int nb = blocks();
#pragma omp parallel for num_threads(nranges) schedule(static, 1)
  for (int t = 0; t < nranges; ++t) {
    std::vector<std::uint8_t>& m = touched_[t];
    m.assign(nb, 0);
    for (int e = ranges_[t]; e < ranges_[t + 1]; ++e) {
      const ClusterEntry& en = entries_[e];
      m[en.ci / kBlock] = 1;
      for (int k = en.j0; k < en.j1; ++k) m[jc_[k] / kBlock] = 1;
    }
  }
}

// Work ranges of about equal cost: a tile each j-cluster, plus one per entry for its set-up and
// reduction.
void ClusterList::split_by_cost(const std::vector<ClusterEntry>& entries, std::size_t tiles,
                                int nranges, std::vector<int>& r) {
  nranges = std::max(1, nranges);
  const long total = static_cast<long>(tiles + entries.size());
  r.assign(nranges + 1, static_cast<int>(entries.size()));
  r[0] = 0;
  long acc = 0;
  int t = 1;
  for (std::size_t e = 0; e < entries.size() && t < nranges; ++e) {
    acc += 1 + entries[e].j1 - entries[e].j0;
    while (t < nranges && acc * nranges >= total * t) r[t++] = static_cast<int>(e) + 1;
  }
}

}  // namespace maic::md
