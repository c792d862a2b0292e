// Engine results -> maic tables (SI on every column), for dem.device.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "engine/granular_state.hpp"
#include "engine/system.hpp"
#include "maic/params.hpp"
#include "maic/table.hpp"

namespace maic::dem_plugin {

// Every time column counts from the field's switch-on at simulation time t_on (the end of the
// settling); settling samples have negative times. The statistics window [t0, t1) is in
// simulation time.
struct Window {
  double t_on = 0.0, t0 = 0.0, t1 = 0.0;
};
// collisions: the shared `collisions` schema plus rebound_velocity, id_1, id_2, reduced_mass,
// effective_radius, for the contacts starting in the window; meta: model, stiffness or E, dt.
Table collisions_table(const dem::System& sys, const Window& w, const Params& p);
// The rows alone (no meta) of the records starting in the window: a chunk of a streamed log.
Table collision_rows_table(const std::vector<dem::CollisionRecord>& records, const Window& w);
// collision_counts: one row per pair type, contacts starting in the window; or from counts
// already taken (a streamed log's).
Table collision_counts_table(const dem::System& sys, const Window& w);
Table collision_counts_table(const std::map<std::string, long>& counts, const Window& w);
// "[a, b) s after the field is switched on"
std::string window_text(const Window& w);
// number_density and mean_speeds from diagnostic samples.
Table number_density_table(const std::vector<dem::Species>& species,
                           const std::vector<dem::DiagnosticSample>& samples, int ncells);
Table mean_speeds_table(const std::vector<dem::Species>& species,
                        const std::vector<dem::DiagnosticSample>& samples);

// The speeds of every particle at one time: v[s] = |v_i| [m/s], w[s] = |w_i| [rad/s] of the
// particles of species s.
struct SpeedSnapshot {
  double t = 0.0;
  std::vector<std::vector<double>> v, w;
};
// speed_distributions: per time, species and bin, the translational and rotational histograms
// (engine/diagnostics.hpp). A top of 0 takes the species' largest speed over all the snapshots
// (1 when all are at rest), so a species' bins are the same at every time.
Table speed_distributions_table(const std::vector<dem::Species>& species,
                                const std::vector<SpeedSnapshot>& snaps, int bins, double v_top,
                                double w_top);

// granular_state: the shared schema (maic/schemas/granular_state.hpp), one row per species and
// slab, averaged over the diagnostic samples of the statistics window.
Table granular_state_table(const std::vector<dem::Species>& species,
                           const dem::GranularStateAverage& avg, const Window& w);
Schema counts_schema();
Schema density_schema();
Schema speeds_schema();
Schema distributions_schema();

}  // namespace maic::dem_plugin
