// Neighbour search for polydisperse spheres: all pairs i < j with |x_j - x_i| < R_i + R_j + extra.
//
// Why two levels: a single cell list needs cells at least as large as the largest pair range, so
// at the thesis mixture's 2.36 mm : 200 um the small spheres would be binned in 2.46 mm cells,
// up to ~1000 of them per cell in a settled bed, and each small sphere would be tested against
// 27 such cells. Here the spheres are split by radius:
//   small: R <= 2 R_min (the species within a factor 2 of the smallest), binned in a fine grid
//          of cell size 2 R_small,max + extra;
//   big:   the rest, binned in a coarse grid of cell size 2 R_max + extra.
// small–small pairs come from the fine grid (half stencil: each pair once), big–big pairs from
// the coarse grid, and small–big pairs from each small sphere's 27 coarse cells (the coarse cell
// is >= R_small + R_big + extra, so that stencil covers every such pair). With one size class
// there is only the fine grid, which is the classic cell list. (Ogarko & Luding, Comput. Phys.
// Commun. 183, 931 (2012) analyse this family of multi-level grids.)
//
// Why hashed cells: the fine cells are small (0.3 mm in a 25 x 25 x 60 mm box is 1.4 M cells)
// while the spheres are few or crowded in a thin bed, so a dense cell array would cost more to
// clear than to fill. Cells are hashed into 2N..4N buckets (Teschner et al., VMV 2003), memory and
// time O(N) whatever the box; a bucket shared by two cells only costs a key comparison.
//
// The output is sorted by (i, j) and holds each pair once, so it does not depend on the thread
// count or the scan order. Buffers are members: no allocation once the sizes have settled.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace maic::dem {

class NeighbourSearch {
 public:
  // pairs: out, (i, j) with i < j, sorted; begin: out, CSR offsets of the pairs with first index
  // i (size n + 1). nthreads: OpenMP threads for the candidate scan (1: serial).
  void find(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad, double extra,
            std::vector<std::int32_t>& pi, std::vector<std::int32_t>& pj, std::vector<int>& begin,
            int nthreads);

  // statistics of the last call (for benchmarks)
  std::size_t candidates() const { return candidates_; }
  int big_count() const { return static_cast<int>(big_.size()); }

 private:
  struct Grid {
    double cs = 0.0, inv = 0.0;
    Eigen::Vector3d lo = Eigen::Vector3d::Zero();
    int shift = 0;                       // 64 - log2(buckets)
    std::vector<int> start;              // bucket offsets (buckets + 1)
    std::vector<std::uint64_t> key;      // cell key per sorted entry
    std::vector<int> id;                 // particle index per sorted entry
    std::vector<double> sx, sy, sz, sr;  // sorted coordinates and radii (contiguous scans)
    std::vector<std::uint64_t> pkey;     // cell key per member (member order)
    std::vector<int> fill;               // counting-sort cursor
    void build(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad,
               const std::vector<int>& members, double cell, const Eigen::Vector3d& origin);
    std::uint64_t cell_key(const Eigen::Vector3d& p) const;
    std::uint32_t bucket(std::uint64_t k) const {
      return static_cast<std::uint32_t>((k * 0x9E3779B97F4A7C15ull) >> shift);
    }
    // the pairs of entry e within the grid (half stencil), and of particle i at p with the
    // grid's members in the 27 cells around p, as (i << 32 | j) into out; cand counts the tests
    void scan_same(int e, double extra, std::vector<std::uint64_t>& out, std::size_t& cand) const;
    void scan_around(int i, const Eigen::Vector3d& p, double xi, double yi, double zi, double ri,
                     std::vector<std::uint64_t>& out, std::size_t& cand) const;
  };
  struct Extent {
    Eigen::Vector3d lo, hi;  // bounding box of the centres [m]
    double rmin, rmax;       // radius range [m]
  };

  // the steps of find
  static Extent extent(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad);
  void build_grids(const std::vector<Eigen::Vector3d>& x, const std::vector<double>& rad,
                   double extra, const Extent& b);
  std::size_t scan(const std::vector<Eigen::Vector3d>& x, double extra, int nth);
  void collect(int n, int nth, std::vector<std::int32_t>& pi, std::vector<std::int32_t>& pj,
               std::vector<int>& begin);

  Grid fine_, coarse_;
  std::vector<int> small_, big_;
  std::vector<std::vector<std::uint64_t>> found_;  // per thread: (i << 32 | j) candidates in range
  std::vector<int> fill_;
  std::size_t candidates_ = 0;
};

}  // namespace maic::dem
