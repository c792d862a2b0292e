// Kinetic theory of a granular gas of hosts (in the spirit of Singh et al., Powder Technol. 121
// (2001) 159-167, who model MAIC with Maxwell-Boltzmann velocities): collision frequencies from
// the granular temperature and solid fraction, and the mean Hertz patch of those collisions.
// SI throughout. T is the granular temperature per unit mass, the variance of one velocity
// component about the local mean [m^2/s^2]; n a number density [1/m^3].
#pragma once

#include <vector>

namespace maic::coating {

// Contact value of the pair distribution g0(nu) = (1 - nu/2) / (1 - nu)^3 [-], Carnahan &
// Starling, J. Chem. Phys. 51 (1969) 635. nu: solid (volume) fraction in [0, 0.6); the
// equation of state is fitted to the fluid branch (nu below freezing, 0.494), and beyond
// random close packing (~0.64) it has no meaning.
double carnahan_starling_g0(double solid_fraction);

// Enskog collision frequency of one particle, omega = 4 n d^2 g0 sqrt(pi T) [1/s], for elastic
// or weakly inelastic smooth spheres of diameter d with Maxwellian velocities (Chapman &
// Cowling, The Mathematical Theory of Non-uniform Gases, 3rd ed. 1970, sec. 16.5; Brilliantov &
// Poschel, Kinetic Theory of Granular Gases, 2004, ch. 6). Collisions per unit volume and time:
// n omega / 2. n >= 0, d > 0, T >= 0, g0 >= 1.
double enskog_collision_frequency(double n, double d, double T, double g0);

// One horizontal slab of the bed.
struct Slab {
  double volume;          // m^3
  double n;               // number density of the hosts [1/m^3]
  double T;               // hosts' granular temperature [m^2/s^2]
  double solid_fraction;  // of all species together (sets g0) [-]
};

// Host-host collisions per second in the bed: sum over slabs of V n omega / 2 [1/s], host
// diameter d [m].
double host_host_collision_rate(const std::vector<Slab>& slabs, double d);

// Mean Hertz patch area <pi a_max^2> [m^2] over the collisions of a Maxwellian gas at
// granular temperature T. The collisions' normal relative speeds g are distributed as
// p(g) = g/(2T) exp(-g^2/(4T)) (flux-weighted normal component of a relative velocity of
// variance 2T per component), and a_max^2 = R* delta_max grows as g^{4/5} (Hertz impact,
// maic::contact::hertz_impact), so <a^2> = a^2(1 m/s) (4T)^{2/5} Gamma(7/5).
double maxwellian_mean_patch_area(double T, double m_star, double R_eff, double E_star);

}  // namespace maic::coating
