// The `granular_state` schema: the hosts' (and every species') number density, solid fraction
// and granular temperature in horizontal slabs, averaged over a statistics window. Written by a
// device-scale model (dem.device), read by kinetic-theory estimates (coating.kinetic_time). Its
// columns are declared once with the row that fills them (maic/table_rows.hpp).
#pragma once

#include <string>

#include "maic/table.hpp"
#include "maic/table_rows.hpp"

namespace maic::schemas {

// One species in one slab (SI).
struct GranularSlab {
  std::string species;
  double z_low = 0, z_high = 0, volume = 0, number_density = 0, solid_fraction = 0,
         granular_temperature = 0;
};

inline const TableRows<GranularSlab>& granular_state_rows() {
  static const TableRows<GranularSlab> rows =
      TableRows<GranularSlab>()
          .add("species", "1", "species name", &GranularSlab::species)
          .add("z_low", "m", "bottom of the slab", &GranularSlab::z_low)
          .add("z_high", "m", "top of the slab", &GranularSlab::z_high)
          .add("volume", "m^3", "volume of the slab", &GranularSlab::volume)
          .add("number_density", "m^-3", "particles of the species per volume",
               &GranularSlab::number_density)
          .add("solid_fraction", "1", "volume fraction of the species",
               &GranularSlab::solid_fraction)
          .add("granular_temperature", "m^2/s^2",
               "variance of one velocity component about the slab's mean velocity",
               &GranularSlab::granular_temperature);
  return rows;
}

inline Schema granular_state() {
  return granular_state_rows().schema(
      "granular_state", "per species and horizontal slab, averaged over the statistics window");
}

}  // namespace maic::schemas
