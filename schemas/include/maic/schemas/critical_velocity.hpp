// The `critical_velocity` schema: the impact speed above which two particles no longer stick.
// Written by md.critical_velocity and impact.sticking_law, read by the impact and coating plugins.
#pragma once

#include "maic/table.hpp"

namespace maic::schemas {

inline Schema critical_velocity() {
  return Schema{
      "critical_velocity",
      {
          {"epsilon", ColumnType::Float64, "J", "Lennard-Jones binding energy"},
          {"molecules", ColumnType::Int64, "1", "molecules per particle"},
          {"diameter", ColumnType::Float64, "m", "particle diameter"},
          {"offset", ColumnType::Float64, "1", "impact offset as a fraction of the diameter"},
          {"angle", ColumnType::Float64, "1", "lattice rotation about z [rad]"},
          {"v_crit", ColumnType::Float64, "m/s", "critical sticking velocity"},
          {"v_stick", ColumnType::Float64, "m/s", "fastest impact seen to stick"},
          {"v_nonstick", ColumnType::Float64, "m/s", "slowest impact seen not to stick"},
      },
      "critical sticking velocity per particle pair and impact geometry"};
}

}  // namespace maic::schemas
