// What coating.coverage (plugin/coverage.cpp) reads, each input checked with a message that
// names it: the DEM's collision window, impact.guest_host's bonds at every coverage level with
// the particle sizes, the sticking criterion's v_crit rows, the dose in one of its three forms
// and the measured coverage to compare with.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/coverage.hpp"
#include "maic/plugin.hpp"
#include "plugin/collision_window.hpp"

namespace maic::coating_plugin::coverage_detail {

// The bonds by level and collision: p = bonded x sticking, disc = rho^2 / r_g^2.
struct BondGrid {
  std::vector<double> levels;
  std::vector<std::int64_t> collisions;    // distinct collision ids, in table order
  std::vector<std::vector<double>> speed;  // [level][j]
  std::vector<std::vector<char>> bonded;   // [level][j]
  std::vector<std::vector<double>> disc;   // [level][j]
};

// The inputs the balance is built from: the host-host collisions of the statistics window, the
// bonds with the particle sizes (the bonds', checked against the collisions' host radius), the
// bonded_<theory> column used and the sticking thresholds.
struct CoverageInputs {
  const Table* collisions = nullptr;
  CollisionWindow window;
  const Table* bonds = nullptr;
  double r_g = 0;  // guest radius [m]
  double d = 0;    // guest diameter [m]
  double D = 0;    // host diameter [m]
  std::string theory;
  BondGrid grid;
  std::vector<double> v_crit;  // [m/s]; empty: no sticking criterion (every bonded guest sticks)
};

CoverageInputs read_inputs(RunContext& ctx);

// theta_dose from the one of dose / guests_per_host / guest_mass_fraction the node gives;
// `source` says which, for the table's meta.
double dose_coverage(const RunContext& ctx, const Table& bonds, double D, double d,
                     std::string& source);

// The `saturation` parameter's choice.
coating::Saturation saturation(const std::string& s);

// The measured coverage to compare with (input `measured`): t [s], coverage [1], uncertainty [1];
// empty when not wired.
struct Measured {
  std::vector<double> t, theta, sigma;
};

Measured read_measured(const RunContext& ctx);

}  // namespace maic::coating_plugin::coverage_detail
