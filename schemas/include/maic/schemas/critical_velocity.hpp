// The `critical_velocity` schema: the impact speed above which two particles no longer stick.
// Written by md.critical_velocity and impact.sticking_law, read by the impact and coating plugins.
// Its columns are declared once with the row that fills them (maic/table_rows.hpp): a writer adds
// its own after them.
#pragma once

#include <cstdint>

#include "maic/table.hpp"
#include "maic/table_rows.hpp"

namespace maic::schemas {

// One particle pair and impact geometry (SI).
struct CriticalVelocity {
  double epsilon = 0;
  std::int64_t molecules = 0;
  double diameter = 0, offset = 0, angle = 0, v_crit = 0, v_stick = 0, v_nonstick = 0;
};

inline const TableRows<CriticalVelocity>& critical_velocity_rows() {
  static const TableRows<CriticalVelocity> rows =
      TableRows<CriticalVelocity>()
          .add("epsilon", "J", "Lennard-Jones binding energy", &CriticalVelocity::epsilon)
          .add("molecules", "1", "molecules per particle", &CriticalVelocity::molecules)
          .add("diameter", "m", "particle diameter", &CriticalVelocity::diameter)
          .add("offset", "1", "impact offset as a fraction of the diameter",
               &CriticalVelocity::offset)
          .add("angle", "1", "lattice rotation about z [rad]", &CriticalVelocity::angle)
          .add("v_crit", "m/s", "critical sticking velocity", &CriticalVelocity::v_crit)
          .add("v_stick", "m/s", "fastest impact seen to stick", &CriticalVelocity::v_stick)
          .add("v_nonstick", "m/s", "slowest impact seen not to stick",
               &CriticalVelocity::v_nonstick);
  return rows;
}

inline Schema critical_velocity() {
  return critical_velocity_rows().schema(
      "critical_velocity", "critical sticking velocity per particle pair and impact geometry");
}

}  // namespace maic::schemas
