// Random insertion into the bottom of the box: the bed then settles from a lower fill height (a
// fall from h takes sqrt(2 h / g): 0.11 s from the 6 cm of the thesis box, 45 ms from 1 cm).
#pragma once

#include <cstdint>
#include <vector>

#include "engine/system.hpp"

namespace maic::dem {

// The explicitly placed particles first (System::insert), then System::insert_random (same seed,
// same rules, clear of the placed ones) in the box cut at box_lo.z + height, those particles
// placed in sys at rest with their dipole directions. height <= 0 or >= the box height is the
// whole box. Throws like insert_random.
void insert_random_below(System& sys, const std::vector<ParticleInit>& placed,
                         const std::vector<int>& counts, std::uint64_t seed, double height);

}  // namespace maic::dem
