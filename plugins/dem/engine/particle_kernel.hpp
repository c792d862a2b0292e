// The per-particle part of a velocity-Verlet step (system.hpp) for "plain" particles, vectorised
// across particles: non-magnetic spheres whose wall forces, if any, are already in their pair
// sums. For particle i it does what System::finish_particle and System::drift do there:
//   F = F_pairs+walls + m g,  tau = R (sum n x F_t) (+ the wall torques: then taken as they are),
//   v += dt/2 F/m, w += dt/2 tau/J (second half kick; finiteness check),
//   v += dt/2 F/m, w += dt/2 tau/J, x += dt v, q <- exp(dt w/2) q (first half kick and drift of
//   the next step; Verlet 1967, as in LIGGGHTS/LAMMPS nve/sphere),
//   and the rebuild test |x - x_build|^2 > (skin/2)^2.
// Every operation is the one the scalar code does, in the same order and without FMA
// contraction (the AVX2 copy has no FMA, and GCC contracts only where FMA exists), so the two
// copies of target_clones and the scalar path give the same bits (particle_lanes.hpp). Eigen's
// orders are written out: a Vector3d's squaredNorm is (x^2 + y^2) + z^2, a quaternion's coefficient
// norm (x^2 + z^2) + (y^2 + w^2), and the quaternion product is that of Eigen's SSE2 kernel
// (Geometry_SIMD.h); tests/dem/test_engine_kernels.cpp compares them bit for bit.
#pragma once

#include <cstdint>

namespace maic::dem::detail {

// Structure-of-arrays views of the System's arrays (soa.hpp), one array per component.
struct Lanes3 {
  double *x, *y, *z;
};
struct LanesQuat {
  double *x, *y, *z, *w;
};
struct PlainParticles {
  Lanes3 pair_force;            // pair (and wall) force sums [N]
  Lanes3 pair_tangential;       // sum n x F_t [N], or the whole torque where walled [N m]
  const std::uint8_t* touched;  // 0: both sums are zero (and not in the arrays)
  const std::uint8_t* walled;   // 1: the torque is already complete (the wall terms are in)
  const double *radius, *mass, *inv_mass, *inv_inertia;  // [m], [kg], [1/kg], [1/(kg m^2)]
  Lanes3 position_at_build;                              // [m]
  Lanes3 position, velocity, omega, force, torque;
  LanesQuat orientation;
  double gx, gy, gz;         // gravity [m/s^2]
  double dt, half_dt;        // [s]
  double rebuild_distance2;  // [m^2]
  bool rotate;               // integrate the orientations
  // write F and tau (the step's own kicks and drift need no stored copy: System::advance
  // stores them where a run ends, store_plain_forces)
  bool store_forces;
};

struct PlainResult {
  int first_nonfinite;  // smallest particle index with a non-finite state, else `end`
  bool moved;           // a particle moved more than skin/2 since the last build
  bool large_rotation;  // a rotation angle beyond the series (left to System's rotate)
};

// Particles [begin, end): finish this step and start the next. A particle whose rotation half
// angle is too large for the series (h^2 >= 0.0025) keeps its orientation; large_rotation tells
// the caller to rotate it.
PlainResult plain_particles(const PlainParticles& a, int begin, int end);

// The wall test of System::near_walls for particles [begin, end), vectorised: a particle in
// contact with a wall (active_mask != 0) or within reach of one (x - lo < R + extra, hi - x <
// R + extra, per axis). Writes near[i] = 0 or 1 for every particle and the indices of the near
// ones, ascending, to list; returns their count.
struct WallReach {
  const double *x, *y, *z, *radius;  // [m]
  const std::uint8_t* active_mask;
  double lo[3], hi[3];  // the box [m]
  double extra;         // the vdW cutoff, or 0 [m]
};
int near_walls(const WallReach& w, int begin, int end, std::uint8_t* near, int* list);

// The half-angle series bound of plain_particles and System's rotate: h^2 below it use the series
inline constexpr double kRotationSeriesLimit = 0.0025;

}  // namespace maic::dem::detail
