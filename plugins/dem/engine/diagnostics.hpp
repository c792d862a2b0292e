// Speed distributions of the particles of one species (thesis Figs 4.22-4.26): histograms of the
// translational speed |v| [m/s] or the rotational speed |w| [rad/s], read from a System's public
// state. The per-step diagnostics (number density, mean speeds) are in system.hpp.
#pragma once

#include <vector>

#include "engine/system.hpp"

namespace maic::dem {

// |v_i| [m/s] (rotational: |w_i| [rad/s]) of every particle of species s, in particle order.
std::vector<double> species_speeds(const System& sys, int species, bool rotational);

// Equal-width bins over [0, top]: edges[k] = k top / bins (bins + 1 edges), counts[k] the values
// in [edges[k], edges[k+1]), the last bin closed at top. With open_top, the last bin also takes
// every value >= top and its upper edge is +inf. The counts sum to values.size() (values must be
// >= 0 and finite; top > 0).
struct Histogram {
  std::vector<double> edges;
  std::vector<long> counts;
};
Histogram histogram(const std::vector<double>& values, int bins, double top, bool open_top);

}  // namespace maic::dem
