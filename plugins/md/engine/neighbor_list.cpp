// The neighbour list of core.hpp ("Neighbour search"): a counting sort of the atoms into
// (hashed) bins, then a Verlet half list per chunk. build() runs the steps of
// NeighborList::Builder in order: bin the atoms, sort them by bucket, then walk each chunk's
// atoms in bin order against the candidate segments of their home bin's half stencil.
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/core.hpp"

namespace maic::md {

namespace {

constexpr int kCellBits = 21;
constexpr std::uint64_t kCellMax = (1ull << kCellBits) - 1;

std::uint64_t pack(std::uint64_t ix, std::uint64_t iy, std::uint64_t iz) {
  return ix | (iy << kCellBits) | (iz << (2 * kCellBits));
}

// The bins of one build. Their edge h >= rlist / 2 (LAMMPS's default binsize), so all
// neighbours of an atom lie within +-2 bins. Periodic boxes of up to ~8 bins per atom index the
// m^3 bins directly ("dense"); open boundaries (and dilute periodic boxes) hash the bin key into
// ~2n buckets.
struct BinGrid {
  double lo[3] = {0.0, 0.0, 0.0};  // open: the lowest atom coordinates [sigma]
  double inv_h = 0.0;              // 1 / bin edge [1/sigma]
  std::int64_t m = 0;              // periodic: bins per edge
  bool periodic = false;
  bool dense = false;
  int bits = 4;  // hashed: log2 of the bucket count
  std::size_t buckets = 0;

  std::size_t bucket(std::uint64_t k) const {
    if (dense)
      return static_cast<std::size_t>(
          (k & kCellMax) + m * (((k >> kCellBits) & kCellMax) + m * (k >> (2 * kCellBits))));
    return static_cast<std::size_t>((k * 0x9E3779B97F4A7C15ull) >> (64 - bits));
  }
};

// Half stencil: offsets in [-2, 2]^3 lexicographically after (0, 0, 0) (z, then y, then x).
// With h >= rlist / 2 no bin of the 5^3 block is farther than rlist, so none is trimmed.
constexpr int kStencilSize = 62;
constexpr std::array<std::array<int, 3>, kStencilSize> half_stencil() {
  std::array<std::array<int, 3>, kStencilSize> s{};
  int ns = 0;
  for (int dz = -2; dz <= 2; ++dz)
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        if (dz > 0 || (dz == 0 && (dy > 0 || (dy == 0 && dx > 0)))) s[ns++] = {dx, dy, dz};
  return s;
}
constexpr auto kHalfStencil = half_stencil();

// A candidate segment of the current home bin: atoms [a0, a1) of the sorted arrays, the bin
// key they must carry (hashed bins), the image shift to subtract and its code.
struct Segment {
  int a0, a1;
  std::uint64_t key;
  double sx, sy, sz;
  std::uint32_t img;
};

// The segments of one home bin. Periodic boxes: bins are stored row by row (x fastest), so the
// 5 bins of a stencil row are one contiguous range (split in two where the row wraps): 12 full
// rows plus the home row (the atoms after this one in its bin, and the 2 bins to its +x side).
// Open boundaries: one segment per non-empty hashed bin of the 62-bin half stencil, filtered by
// key (hash collisions). Segment 0 is the home segment; its a0 is set per atom.
struct HomeSegments {
  Segment seg[64];
  int n = 0;
  std::size_t cap = 0;  // candidates of the home bin (upper bound per atom)

  void add(const double* shifts, int a0, int a1, std::uint64_t key, int ix, int iy, int iz) {
    if (a0 >= a1) return;
    const int code = (ix + 1) + 3 * (iy + 1) + 9 * (iz + 1);
    seg[n++] = {a0,
                a1,
                key,
                shifts[3 * code],
                shifts[3 * code + 1],
                shifts[3 * code + 2],
                static_cast<std::uint32_t>(code) << NeighborList::kImageShift};
  }
  void add_home(int a0, int a1, std::uint64_t key) {
    seg[n++] = {a0, a1, key, 0.0, 0.0, 0.0, 13u << NeighborList::kImageShift};
  }
  void count_candidates() {
    cap = 0;
    for (int s = 0; s < n; ++s) cap += static_cast<std::size_t>(seg[s].a1 - seg[s].a0);
  }
};

}  // namespace

// The state one build shares between its steps: the list's buffers, the atoms and the bins.
struct NeighborList::Builder {
  NeighborList& nl;
  const double* pos;
  int n;
  int nchunks;
  double r2max;
  BinGrid grid;

  void bin_atoms(const Box& box, double rlist);
  void set_image_shifts(const Box& box);
  void sort_by_bin();
  void build_chunk(int t) const;
  void find_dense_segments(const std::int64_t c[3], HomeSegments& s) const;
  void find_hashed_segments(std::uint64_t home, const std::int64_t c[3], HomeSegments& s) const;
  template <bool Dense>
  std::size_t scan_candidates(int a, const HomeSegments& s, std::uint32_t* out) const;
};

std::size_t NeighborList::pair_count() const {
  std::size_t s = 0;
  for (const auto& c : chunks_) s += c.nbr.size();
  return s;
}

void NeighborList::build(const double* pos, int n, const Box& box, double rlist, int nchunks) {
  if (n >= (1 << kImageShift)) throw std::length_error("md: at most 2^26 atoms per system");
  nchunks = std::max(1, nchunks);
  chunks_.resize(nchunks);
  scratch_.resize(nchunks);
  Builder b{*this, pos, n, nchunks, rlist * rlist, {}};
  b.bin_atoms(box, rlist);
  b.set_image_shifts(box);
  b.sort_by_bin();
#pragma omp parallel for num_threads(nchunks) schedule(static, 1)
  for (int t = 0; t < nchunks; ++t) b.build_chunk(t);
}

// The bin key of every atom, a whole bin coordinate per axis packed in kCellBits bits each.
void NeighborList::Builder::bin_atoms(const Box& box, double rlist) {
  BinGrid& g = grid;
  g.periodic = box.periodic;
  g.inv_h = 2.0 / rlist;
  if (g.periodic) {
    if (std::floor(box.length / rlist) < 3)
      throw std::invalid_argument(
          "md: periodic box edge " + std::to_string(box.length) +
          " sigma is shorter than 3 (rc + skin) = " + std::to_string(3 * rlist));
    g.m = static_cast<std::int64_t>(std::floor(2.0 * box.length / rlist));  // >= 6
    g.inv_h = static_cast<double>(g.m) / box.length;
  } else if (n > 0) {
    double l0 = 1e300, l1 = 1e300, l2 = 1e300;
#pragma omp parallel for num_threads(nchunks) schedule(static) reduction(min : l0, l1, l2)
    for (int i = 0; i < n; ++i) {
      l0 = std::min(l0, pos[3 * i]);
      l1 = std::min(l1, pos[3 * i + 1]);
      l2 = std::min(l2, pos[3 * i + 2]);
    }
    g.lo[0] = l0, g.lo[1] = l1, g.lo[2] = l2;
  }
  while ((1 << g.bits) < 2 * n) ++g.bits;
  g.dense = g.periodic && g.m * g.m * g.m <= 8 * static_cast<std::int64_t>(n) + 4096;
  g.buckets = g.dense ? static_cast<std::size_t>(g.m * g.m * g.m) : std::size_t{1} << g.bits;
  nl.key_.resize(n);
  std::uint64_t* key = nl.key_.data();
  const double lo[3] = {g.lo[0], g.lo[1], g.lo[2]}, inv_h = g.inv_h;
  const bool periodic = g.periodic;
  const std::int64_t m = g.m;
#pragma omp parallel for num_threads(nchunks) schedule(static)
  for (int i = 0; i < n; ++i) {
    std::uint64_t c[3];
    for (int d = 0; d < 3; ++d) {
      const double u = (pos[3 * i + d] - lo[d]) * inv_h;
      std::uint64_t k = u > 0.0 ? static_cast<std::uint64_t>(std::min(u, 2.0e6)) : 0;
      if (periodic) k = std::min<std::uint64_t>(k, static_cast<std::uint64_t>(m - 1));
      c[d] = std::min(k, kCellMax);  // clamping keeps adjacency (monotone), so it stays exact
    }
    key[i] = pack(c[0], c[1], c[2]);
  }
}

void NeighborList::Builder::set_image_shifts(const Box& box) {
  const double L = box.periodic ? box.length : 0.0;
  for (int s = 0; s < 27; ++s) {
    const int sx = s % 3 - 1, sy = (s / 3) % 3 - 1, sz = s / 9 - 1;
    nl.shifts_[3 * s] = sx * L;
    nl.shifts_[3 * s + 1] = sy * L;
    nl.shifts_[3 * s + 2] = sz * L;
  }
}

// Counting sort of the atoms by bucket, stable in atom index (so deterministic); the positions
// are copied in that order so that a bin's candidates are read contiguously.
void NeighborList::Builder::sort_by_bin() {
  const BinGrid g = grid;
  const std::vector<std::uint64_t>& key = nl.key_;
  std::vector<int>& start = nl.bucket_start_;
  start.assign(g.buckets + 1, 0);
  for (int i = 0; i < n; ++i) ++start[g.bucket(key[i]) + 1];
  for (std::size_t b = 0; b < g.buckets; ++b) start[b + 1] += start[b];
  nl.sorted_.resize(n);
  nl.sorted_key_.resize(n);
  nl.sorted_pos_.resize(3 * static_cast<std::size_t>(n));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < n; ++i) {
      const int at = fill[g.bucket(key[i])]++;
      nl.sorted_[at] = i;
      nl.sorted_key_[at] = key[i];
    }
  }
  const int* sorted = nl.sorted_.data();
  double* sorted_pos = nl.sorted_pos_.data();
#pragma omp parallel for num_threads(nchunks) schedule(static)
  for (int a = 0; a < n; ++a)
    for (int d = 0; d < 3; ++d) sorted_pos[3 * a + d] = pos[3 * sorted[a] + d];
}

// The segments of home bin c of a dense periodic grid: the home row, then the 12 full rows of
// the half stencil, each wrapped in x (and y, z) across the box.
void NeighborList::Builder::find_dense_segments(const std::int64_t c[3], HomeSegments& s) const {
  const std::int64_t m = grid.m;
  const int* start = nl.bucket_start_.data();
  const double* shifts = nl.shifts_.data();
  const auto row = [&](std::int64_t y, std::int64_t z, int x0, int iy, int iz, bool is_home) {
    // bins x0..cx+2 of row (y, z), wrapped in x
    const std::int64_t base = m * (y + m * z);
    const std::int64_t lo = std::max<std::int64_t>(x0, 0);
    const std::int64_t hi = std::min<std::int64_t>(c[0] + 2, m - 1);
    if (is_home)  // home segment: a0 is moved to the atom after the current one
      s.add_home(start[base + lo], start[base + hi + 1], 0);
    else
      s.add(shifts, start[base + lo], start[base + hi + 1], 0, 0, iy, iz);
    if (x0 < 0) s.add(shifts, start[base + m + x0], start[base + m], 0, -1, iy, iz);
    if (c[0] + 2 >= m) s.add(shifts, start[base], start[base + c[0] + 2 - m + 1], 0, 1, iy, iz);
  };
  row(c[1], c[2], static_cast<int>(c[0]), 0, 0, true);
  for (int dz = 0; dz <= 2; ++dz)
    for (int dy = -2; dy <= 2; ++dy) {
      if (dz == 0 && dy <= 0) continue;
      std::int64_t y = c[1] + dy, z = c[2] + dz;
      int iy = 0, iz = 0;
      if (y < 0) y += m, iy = -1;
      if (y >= m) y -= m, iy = 1;
      if (z >= m) z -= m, iz = 1;
      row(y, z, static_cast<int>(c[0]) - 2, iy, iz, false);
    }
}

// The segments of home bin `home` (coordinates c) of a hashed grid: the home bucket, then one
// bucket per bin of the half stencil (wrapped across a periodic box).
void NeighborList::Builder::find_hashed_segments(std::uint64_t home, const std::int64_t c[3],
                                                 HomeSegments& s) const {
  const BinGrid& g = grid;
  const int* start = nl.bucket_start_.data();
  const double* shifts = nl.shifts_.data();
  const std::size_t hb = g.bucket(home);
  s.add_home(start[hb], start[hb + 1], home);
  for (const auto& off : kHalfStencil) {
    std::int64_t q[3];
    bool skip = false;
    int img[3] = {0, 0, 0};
    for (int d = 0; d < 3; ++d) {
      q[d] = c[d] + off[d];
      if (g.periodic) {
        if (q[d] < 0) q[d] += g.m, img[d] = -1;
        if (q[d] >= g.m) q[d] -= g.m, img[d] = 1;
      }
      skip = skip || q[d] < 0 || q[d] > static_cast<std::int64_t>(kCellMax);
    }
    if (skip) continue;
    const std::uint64_t qk = pack(q[0], q[1], q[2]);
    const std::size_t b = g.bucket(qk);
    s.add(shifts, start[b], start[b + 1], qk, img[0], img[1], img[2]);
  }
}

// The neighbours of sorted atom a among the candidates: appended branch-free to out (each
// candidate is written, and kept by advancing the count). Hashed bins also check the key.
template <bool Dense>
std::size_t NeighborList::Builder::scan_candidates(int a, const HomeSegments& s,
                                                   std::uint32_t* out) const {
  const double* sp = nl.sorted_pos_.data();
  const int* sid = nl.sorted_.data();
  const std::uint64_t* skey = nl.sorted_key_.data();
  const double xi = sp[3 * a], yi = sp[3 * a + 1], zi = sp[3 * a + 2];
  const double r2 = r2max;
  std::size_t cnt = 0;
  for (int k = 0; k < s.n; ++k) {
    const Segment& q = s.seg[k];
    const double px = xi - q.sx, py = yi - q.sy, pz = zi - q.sz;
    for (int b = q.a0; b < q.a1; ++b) {
      const double ddx = px - sp[3 * b], ddy = py - sp[3 * b + 1], ddz = pz - sp[3 * b + 2];
      out[cnt] = static_cast<std::uint32_t>(sid[b]) | q.img;
      if constexpr (Dense)  // no hash collisions
        cnt += ddx * ddx + ddy * ddy + ddz * ddz < r2;
      else
        cnt += (ddx * ddx + ddy * ddy + ddz * ddz < r2) & (skey[b] == q.key);
    }
  }
  return cnt;
}

// Chunk t: its atoms [i0, i1) visited in bin order (the sorted arrays), so the stencil is set
// up once per bin and the candidates are read contiguously; then the lists are laid out in atom
// order (CSR over [i0, i1)).
void NeighborList::Builder::build_chunk(int t) const {
  Chunk& ch = nl.chunks_[t];
  Scratch& sc = nl.scratch_[t];
  ch.i0 = static_cast<int>(static_cast<long long>(n) * t / nchunks);
  ch.i1 = static_cast<int>(static_cast<long long>(n) * (t + 1) / nchunks);
  const int len = ch.i1 - ch.i0;
  sc.off.assign(len + 1, 0);
  sc.at.assign(len, 0);
  const int* sorted = nl.sorted_.data();
  const std::uint64_t* sorted_key = nl.sorted_key_.data();
  HomeSegments segs;
  std::uint64_t home = ~std::uint64_t{0};
  std::size_t used = 0;  // entries of sc.nbr in use
  for (int a = 0; a < n; ++a) {
    const int i = sorted[a];
    if (i < ch.i0 || i >= ch.i1) continue;
    const std::uint64_t k = sorted_key[a];
    if (k != home) {
      home = k;
      segs.n = 0;
      const std::int64_t c[3] = {static_cast<std::int64_t>(k & kCellMax),
                                 static_cast<std::int64_t>((k >> kCellBits) & kCellMax),
                                 static_cast<std::int64_t>(k >> (2 * kCellBits))};
      grid.dense ? find_dense_segments(c, segs) : find_hashed_segments(k, c, segs);
      segs.count_candidates();
    }
    segs.seg[0].a0 = a + 1;
    const std::size_t o0 = used;
    if (sc.nbr.size() < o0 + segs.cap) sc.nbr.resize(2 * (o0 + segs.cap));
    std::uint32_t* out = sc.nbr.data() + o0;
    const std::size_t cnt =
        grid.dense ? scan_candidates<true>(a, segs, out) : scan_candidates<false>(a, segs, out);
    used += cnt;
    sc.at[i - ch.i0] = static_cast<int>(o0);
    sc.off[i - ch.i0 + 1] = static_cast<int>(cnt);
  }
  ch.start.resize(len + 1);
  ch.start[0] = 0;
  for (int r = 0; r < len; ++r) ch.start[r + 1] = ch.start[r] + sc.off[r + 1];
  ch.nbr.resize(used);
  for (int r = 0; r < len; ++r)
    std::copy_n(sc.nbr.data() + sc.at[r], sc.off[r + 1], ch.nbr.data() + ch.start[r]);
}

}  // namespace maic::md
