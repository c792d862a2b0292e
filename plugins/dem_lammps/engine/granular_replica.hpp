// One contact of LAMMPS's pair granular (hertz/material, damping tsuji or velocity, tangential
// mindlin; no rolling or twisting resistance), evaluated as its compute() does, for the
// collision log (device_steps.cpp): the normal force F_n (with its damping) and the tangential
// force of the step, with the pair's shear displacement carried by the caller.
//
// Why a replica: LAMMPS keeps the shear history inside fix neigh/history, which its library
// interface does not expose, and reading the forces through compute pair/local needs two more
// neighbour list builds a step and a list rebuilt at every step (docs/dem_lammps.md, "The
// collision log"). Written from src/GRANULAR/pair_granular.cpp, compute(), 29 Sep 2021,
// operation by operation (the history's frame update and the rescale at the Coulomb cap
// included); test LammpsRebound.ListReadingEqualsLammpsCompute holds it to LAMMPS's own
// single() through compute pair/local.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross

#include "engine/granular_coeffs.hpp"

namespace maic::dem_lammps {

struct ReplicaCoeffs {
  double kn = 0.0;        // normal_coeffs[0]: 4/3 E* [Pa]
  double damp = 0.0;      // normal_coeffs[1]: tsuji's alpha, or 0 [-]
  double kt = 0.0;        // tangential_coeffs[0] [Pa]
  double x_gammat = 0.0;  // tangential_coeffs[1] [-]
  double mu = 0.0;        // tangential_coeffs[2] [-]
};
// What LAMMPS's coeff() makes of the keywords we give it (pair_coeff; fix wall/gran differs and
// is read from its own contact array).
ReplicaCoeffs replica_coeffs(const GranularCoeffs& g);

struct ReplicaResult {
  double fn = 0.0;  // F_ntot, repulsive > 0 [N]
  double ft = 0.0;  // |F_t| [N]
};

// Atom i and j (x, v, omega, radius, mass), the shear displacement h of the pair in i's frame
// (updated in place, as the history is), dt [s]; update = false at a run's setup, where LAMMPS
// does not advance the history.
ReplicaResult replica_contact(const ReplicaCoeffs& c, const Eigen::Vector3d& xi,
                              const Eigen::Vector3d& xj, const Eigen::Vector3d& vi,
                              const Eigen::Vector3d& vj, const Eigen::Vector3d& wi,
                              const Eigen::Vector3d& wj, double ri, double rj, double mi, double mj,
                              Eigen::Vector3d& h, double dt, bool update);

}  // namespace maic::dem_lammps
