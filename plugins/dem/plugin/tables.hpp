// Engine results -> maic tables (SI on every column), for dem.device.
#pragma once

#include "engine/system.hpp"
#include "maic/params.hpp"
#include "maic/table.hpp"

namespace maic::dem_plugin {

// collisions: the shared `collisions` schema plus rebound_velocity, id_1, id_2, reduced_mass,
// effective_radius, for the contacts starting at t >= t0; meta: model, stiffness or E, dt.
Table collisions_table(const dem::System& sys, double t0, const Params& p);
// collision_counts: one row per pair type, contacts starting in [t0, t1).
Table collision_counts_table(const dem::System& sys, double t0, double t1);
// number_density and mean_speeds from the engine's diagnostic samples.
Table number_density_table(const dem::System& sys, int ncells);
Table mean_speeds_table(const dem::System& sys);

Schema counts_schema();
Schema density_schema();
Schema speeds_schema();

}  // namespace maic::dem_plugin
