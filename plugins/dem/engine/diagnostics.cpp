#include "engine/diagnostics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace maic::dem {

std::vector<double> species_speeds(const System& sys, int species, bool rotational) {
  std::vector<double> out;
  for (int i = 0; i < sys.size(); ++i)
    if (sys.species_of(i) == species)
      out.push_back(rotational ? sys.omega(i).norm() : sys.velocity(i).norm());
  return out;
}

Histogram histogram(const std::vector<double>& values, int bins, double top, bool open_top) {
  if (bins < 1 || !(top > 0.0) || !std::isfinite(top))
    throw std::invalid_argument("dem: histogram needs bins >= 1 and a finite top > 0");
  Histogram h;
  h.edges.resize(static_cast<std::size_t>(bins) + 1);
  for (int k = 0; k <= bins; ++k) h.edges[k] = top * k / bins;
  if (open_top) h.edges[bins] = std::numeric_limits<double>::infinity();
  h.counts.assign(static_cast<std::size_t>(bins), 0);
  for (double v : values) {
    if (!(v >= 0.0) || !std::isfinite(v))
      throw std::invalid_argument("dem: histogram of a negative or non-finite speed");
    if (v > top && !open_top)
      throw std::invalid_argument("dem: histogram value above the top edge");
    // v / top * bins, not v / width: the edges above are top * k / bins; the loops below put a
    // value on an edge into the bin that starts there despite rounding
    int k = static_cast<int>(std::min(v / top * bins, static_cast<double>(bins - 1)));
    while (k > 0 && v < h.edges[k]) --k;
    while (k + 1 < bins && v >= h.edges[k + 1]) ++k;
    ++h.counts[k];
  }
  return h;
}

}  // namespace maic::dem
