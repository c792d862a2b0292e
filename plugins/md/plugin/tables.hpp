// Engine results -> maic tables (SI), for the md plugin.
#pragma once

#include <string>

#include "engine/adhesion.hpp"
#include "engine/collision.hpp"
#include "maic/table.hpp"

namespace maic::md_plugin {

// history: one row per regular sample (time, separation, relative_velocity, temperature_1,
// temperature_2, potential_energy, kinetic_energy, total_energy, exchanged, neck_diameter,
// force_x, relative_velocity_x, evaporated); the schema and the table from one list of columns.
Schema history_schema();
Table history_table(const md::CollisionResult& r, const md::Units& u);

// outcome: one row (outcome, final_relative_velocity, restitution, contact_time, evaporated,
// diameter, final_relative_velocity_x, diameter_2, steps, approach_steps, extensions, reason).
Schema outcome_schema();
Table outcome_table(const md::CollisionResult& r, const md::PairSystem& sys, const md::Units& u);

// adhesion: one row, the measured neck (last sample, mean over the last window_steps) next to
// the zero-load JKR, DMT and Maugis-Dugdale necks, the LJ crystal's constants they use, and the
// mean attraction during the approach next to Hamaker's force (engine/adhesion.hpp).
Table adhesion_table(const md::CollisionResult& r, long window_steps, const md::NeckEstimate& e,
                     const md::ApproachSummary& a, const md::Units& u);

// critical_velocity (shared schema + v_spread, runs) and the per-run table.
Table critical_velocity_table(const md::CriticalVelocityResult& r,
                              const md::CriticalVelocitySpec& s, double offset, double angle);
Table runs_table(const md::CriticalVelocityResult& r);
// One row per seed: seed, bracketed, v_crit, v_stick, v_nonstick, runs, no_contact.
Table seeds_table(const md::CriticalVelocityResult& r);

// The outcome criterion in words (engine/collision.hpp), recorded in the tables' meta.
std::string outcome_criterion();

}  // namespace maic::md_plugin
