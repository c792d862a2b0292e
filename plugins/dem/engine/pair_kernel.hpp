// The Hertz–Mindlin pair contacts of a step, four pairs per block in V4 lanes
// (particle_lanes.hpp): the bulk of a dense bed's step, where each contact (a chain of three
// square roots, a division and the friction cap's two branches, ~150 cycles) ran one after the
// other and its branches mispredicted. For each pair it does what System::pair_force does
// (system_pair_forces.hpp: the kinematics, contact_touch.hpp's touch with HertzMindlin::force —
// Hertz 1882, Mindlin 1949, the damping of Params::damping — the collision record's maxima and
// the van der Waals force of thesis eq 4.3), in the scalar code's operations and order (Eigen's
// written out; branches as selects; no FMA), so every lane has the scalar bits; tests/dem
// (DemKernels.PairKernelEqualsScalarPairs) and the state hashes check it.
// Only pairs in reach come here (System::pair_in_reach); a pair whose contact ends this step
// (history open, no overlap: its record is closed by System::end_contact) is left to the scalar
// code, as are the last count % 4 pairs.
#pragma once

#include <cstdint>

#include "engine/contact.hpp"
#include "engine/particle_kernel.hpp"

namespace maic::dem::detail {

struct PairContacts {
  const int* pairs;  // the pair indices k in reach, ascending
  int count;
  const std::int32_t *pi, *pj;       // PairList::i, j
  Lanes3 position, velocity, omega;  // [m], [m/s], [rad/s]
  const double* radius;              // [m]
  const int* species;
  const PairCoeffs* coeffs;  // System's table: species si <= sj at si (species_count + 1) + sj
  int species_count;
  ContactHistory* history;         // per pair
  std::uint8_t* open;              // per pair: history.active (PairList::open)
  ContactLog* log;                 // per pair, or null without the collision log
  double dt;                       // [s]
  double t;                        // the step's time: a record's start [s]
  double hamaker;                  // [J]; 0: no van der Waals
  double vdw_cutoff, vdw_min_sep;  // [m]
  // out, per entry of `pairs`: the force on i [N] and n x F_t [N], as pair_force's fo and to
  Lanes3 force, tangential;
  std::uint8_t* scalar;  // out, per entry: 1 if the entry was left to the scalar pair_force
};

// The first count - count % 4 entries: their histories and records updated and their force and
// n x F_t written, except those flagged in `scalar`. Returns how many it looked at; ratio: the
// largest |F_t| / (mu F_N), raised as touch raises it.
int pair_contacts(const PairContacts& a, double& ratio);

}  // namespace maic::dem::detail
