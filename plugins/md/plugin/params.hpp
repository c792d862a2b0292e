// The parameters md.collision and md.critical_velocity share, their checks, and their
// conversion to the engine's inputs (reduced LJ units, engine/units.hpp).
#pragma once

#include <cstdint>
#include <exception>
#include <vector>

#include "engine/collision.hpp"
#include "engine/relax.hpp"
#include "maic/params.hpp"
#include "maic/table.hpp"

namespace maic::md_plugin {

// Particle 2's equilibration seed is the node's seed plus this (engine/collision.hpp).
inline constexpr std::uint64_t kSecondParticle = 0x9E3779B97F4A7C15ull;

// The material, particles, placement, run length and equilibration parameters of both
// components, in this order (their order is part of each component's declaration).
std::vector<ParamSpec> common_params();
// The checks both components' validate hooks make: kernel (avx2 on a CPU without it),
// molecules_2, window_steps, sample_every.
void check_common(const Params& p);
// Throws when the offset keeps every pair of molecules beyond the cutoff.
void check_reach(const Params& p);

md::Units units(const Params& p);
md::MDParams md_params(const Params& p, int threads);
md::EquilibrationParams eq_params(const Params& p);
md::CollisionParams collision_params(const Params& p, const md::Units& u);
// Molecules of particle 2 (molecules_2, or molecules when it is 0).
int molecules_2(const Params& p);

// The units, cutoff, time step, target KE, diameter definition and epsilon_12 in a table's meta.
void set_meta(Table& t, const Params& p, const md::Units& u, const md::MDParams& m);

// An engine exception as a maic::Error naming the node's parameter where the engine names its
// own quantity.
[[noreturn]] void rethrow_engine(const std::exception& e);

}  // namespace maic::md_plugin
