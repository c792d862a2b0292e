// The real-material load of each DEM collision (issue 8; ERRATA I40, I41): impact.guest_host can
// rebuild each collision's peak force from its impact speed by Hertz impact theory with the
// colliding species' real moduli instead of taking the DEM's, whose softened springs make it
// scale as the square root of their stiffness. The rebuilding is maic::contact's
// (maic/contact/impact_forces.hpp, shared with coating.contact_area_time), the columns it reads
// are checked by the collisions schema (maic/schemas/collisions.hpp); this adds the species'
// materials, the means and the moduli for the bonds table's meta, and maic errors.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "maic/table.hpp"
#include "plugin/materials.hpp"

namespace maic::impact_plugin {

struct RebuiltForces {
  std::vector<double> force;  // per row of the collisions table (0 where not selected) [N]
  double mean_dem = 0;        // mean of the DEM's max_normal_force over the rows [N]
  double mean_rebuilt = 0;    // mean of the rebuilt forces [N]
  std::string moduli;         // "host-host: E* 1.9e+09 Pa, ..." (for the table's meta)
};

// rows: the selected rows; materials: the material of each species named in their pairs. Throws
// maic::Error naming the missing column, species or bad value.
RebuiltForces hertz_impact_forces(const Table& collisions, const std::vector<std::size_t>& rows,
                                  const std::map<std::string, Material>& materials);

}  // namespace maic::impact_plugin
