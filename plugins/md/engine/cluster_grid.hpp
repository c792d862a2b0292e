// The column grid of one cluster-list build (cluster_list.cpp sorts into it, cluster_tiles.cpp
// searches it).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "engine/cluster_list.hpp"

namespace maic::md {

// Columns of edge a in x-y. Periodic: m x m columns of edge L/m. Open: columns from x-y origin
// lo, keyed (cy << 32) | cx.
struct ClusterList::Grid {
  bool periodic = false;
  double L = 0.0, a = 1.0, lo[2] = {0.0, 0.0};
  int m = 1;      // periodic: columns per edge
  int reach = 1;  // columns to search on each side: ceil(rlist / a)

  std::uint64_t key(int cx, int cy) const {
    return periodic ? static_cast<std::uint64_t>(cy) * m + cx
                    : (static_cast<std::uint64_t>(cy) << 32) | static_cast<std::uint32_t>(cx);
  }
  int cell(double x, int d) const {
    const double c = std::floor((x - lo[d]) / a);
    return periodic ? std::clamp(static_cast<int>(c), 0, m - 1)
                    : static_cast<int>(std::clamp(c, 0.0, 2.0e9));
  }
};

}  // namespace maic::md
