// The Walton–Braun contacts of particles resting on the floor (the z- wall), four at a time: the
// bulk of a late step of the thesis mixture, where every host lies on the floor and the contacts
// (a chain of ~200 dependent operations with a division, two square roots and a cube root) ran
// one after the other. For each contact it does what System::wall_contacts does for one wall
// (contact_touch.hpp's touch with WaltonBraun::force: thesis eqs 4.5–4.15, Walton & Braun 1986,
// Walton 1993; the collision record's maxima), in the scalar code's operations and order (Eigen's
// written out as in particle_kernel.hpp; branches as selects; no FMA), so every lane has the
// scalar bits; tests/dem (DemKernels.FloorKernelEqualsScalarWalls) and the state hashes check it.
// Only the common case comes here: a particle touching the floor and no other wall, its contact
// already open (so no record starts or ends), no van der Waals, gamma = 1/3; the rest, and the
// last count % 4 entries, stay with the scalar code.
#pragma once

#include <cstdint>

#include "engine/contact.hpp"
#include "engine/particle_kernel.hpp"

namespace maic::dem::detail {

// One floor contact: particle i, its overlap with the floor (R - (z - z_lo)) [m] and its wall
// coefficients.
struct FloorEntry {
  int i;
  double alpha;
  const PairCoeffs* coeffs;
};

struct FloorContacts {
  const FloorEntry* entries;
  int count;
  Lanes3 velocity, omega;   // [m/s], [rad/s]
  Lanes3 pair_force;        // in: the pair force sums; out: plus the floor's force [N]
  Lanes3 pair_tangential;   // in: sum n x F_t [N]; out: the whole torque [N m]
  std::uint8_t* touched;    // in: 0 if the pair sums are zero (and not in the arrays); out: 1
  const double* radius;     // [m]
  ContactHistory* history;  // slot 6 i + 4 is particle i's floor contact
  ContactLog* log;          // likewise, or null without the collision log
  double dt;                // [s]
  double t_force_end;       // t + dt: the record's end of force for a contact with F_N != 0
};

// The first count - count % 4 entries: their floor contacts' histories and records updated, their
// force and torque sums written (sums of all four touched). Returns how many it did; ratio: the
// largest |F_t| / (mu F_N), raised as touch raises it.
int floor_contacts(const FloorContacts& a, double& ratio);

}  // namespace maic::dem::detail
