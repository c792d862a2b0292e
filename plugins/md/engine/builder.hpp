// FCC nanoparticle builder (reduced LJ units).
//
// Lattice constant: the zero-temperature FCC crystal's equilibrium for the truncated-shifted
// potential, found by minimising the lattice energy per atom
//   e(a) = 1/2 sum_{R != 0, |R| < rc} phi(|R|)        [epsilon]     (R over the FCC lattice)
// over a (golden-section search). At the minimum de/da = 1/(2a) sum phi'(|R|) |R| = 0, i.e. zero
// pressure at T = 0. For rc = 2.5 sigma this gives a ~ 1.55 sigma, reduced density 4/a^3 ~ 1.075
// (docs/modelling-notes.md "MD"), not the 2^(1/6) sqrt(2) sigma of nearest-neighbour-only LJ.
//
// Sphere: the N lattice sites nearest to a tetrahedral interstitial site (a/4)(1,1,1) (the
// centre used by the LAMMPS anchor deck). Distances are exact integers in (a/4)^2, so the
// choice is exact; ties on the last shell are broken by (z, y, x) in lattice coordinates. Cost
// O(N log N). The sites are shifted to their centre of mass and rotated by `angle` [rad] about z
// (mirror pairs: opposite angles, since the cubic lattice is symmetric under x -> -x).
//
// Particle diameter (used for offsets and placement): D = 2 R_max + sigma, where R_max is the
// largest distance of a site from the centre of mass (docs/modelling-notes.md "MD").
#pragma once

#include <vector>

#include "engine/core.hpp"

namespace maic::md {

double fcc_energy_per_atom(double a, const LJ& lj);
double fcc_denergy_da(double a, const LJ& lj);  // [epsilon/sigma]
// Equilibrium (minimum-energy) FCC lattice constant [sigma] for the potential.
double fcc_equilibrium_lattice_constant(const LJ& lj);

struct ParticleShape {
  std::vector<double> pos;  // flat xyz, centre of mass at 0 [sigma]
  double lattice_constant = 0.0;
  double r_max = 0.0;     // [sigma]
  double diameter = 0.0;  // D = 2 r_max + 1 [sigma]
};

ParticleShape build_fcc_sphere(int n, double lattice_constant, double angle_rad = 0.0);

}  // namespace maic::md
