// The `granular_state` schema: the hosts' (and every species') number density, solid fraction
// and granular temperature in horizontal slabs, averaged over a statistics window. Written by a
// device-scale model (dem.device), read by kinetic-theory estimates (coating.kinetic_time).
#pragma once

#include "maic/table.hpp"

namespace maic::schemas {

inline Schema granular_state() {
  return Schema{
      "granular_state",
      {
          {"species", ColumnType::String, "1", "species name"},
          {"z_low", ColumnType::Float64, "m", "bottom of the slab"},
          {"z_high", ColumnType::Float64, "m", "top of the slab"},
          {"volume", ColumnType::Float64, "m^3", "volume of the slab"},
          {"number_density", ColumnType::Float64, "m^-3", "particles of the species per volume"},
          {"solid_fraction", ColumnType::Float64, "1", "volume fraction of the species"},
          {"granular_temperature", ColumnType::Float64, "m^2/s^2",
           "variance of one velocity component about the slab's mean velocity"},
      },
      "per species and horizontal slab, averaged over the statistics window"};
}

}  // namespace maic::schemas
