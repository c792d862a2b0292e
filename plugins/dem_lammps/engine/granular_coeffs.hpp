// dem.device's Hertz–Mindlin contact as LAMMPS's `pair_style granular` and `fix wall/gran
// granular` take it (LAMMPS 29 Sep 2021, the version Debian packages). Derived from LAMMPS's
// source at that tag (src/GRANULAR/pair_granular.cpp: compute(), coeff(), mix_stiffnessE;
// fix_wall_gran.cpp: the hertz/material arguments, init()) and from contact_hertz_mindlin.hpp;
// the derivation is in docs/dem_lammps.md. SI units.
#pragma once

#include <string>

#include "engine/contact.hpp"

namespace maic::dem_lammps {

// LAMMPS's `damping tsuji`: the coefficient alpha(e) its coeff() computes from the restitution
// it is given, a sixth-order fit (Tsuji, Tanaka & Ishida 1992); the normal damping force is
// alpha sqrt(m* k_n) v_n with k_n = 4/3 E* sqrt(R* delta). Decreasing on [0, 1].
double tsuji_alpha(double e);
// The e whose tsuji_alpha is c, in [0, 1] (bisection, |error| < 1e-15). Throws
// std::invalid_argument when c lies outside [tsuji_alpha(1), tsuji_alpha(0)] = [3e-4, 1.2728].
double tsuji_input_for(double c);

// One contact's keywords for LAMMPS.
struct GranularCoeffs {
  double youngs = 0.0;    // E given to hertz/material [Pa]
  double damping = 0.0;   // its second value: the restitution given to damping tsuji [-], or
                          // 0 with damping velocity (an elastic contact)
  bool elastic = false;   // no damping at all (e = 1): `damping velocity` with coefficient 0
  double poisson = 0.0;   // nu given to hertz/material [-]
  double kt = 0.0;        // mindlin's kt [Pa]: 8 G*
  double x_gammat = 0.0;  // tangential damping over normal damping [-]
  double friction = 0.0;  // Coulomb mu [-]
};

// The keywords that give pair granular the contact of c (our E*, G*, beta and mu of the pair):
//   E = 2 (1 - nu^2) E*   (coeff() mixes E/(2(1 - nu^2)) for an explicit pair_coeff I J)
//   alpha = sqrt(5) beta  (our gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*), S_n = 2 E* a, is
//                          sqrt(5) beta sqrt(m* k_n)), passed as tsuji_input_for(alpha)
//   kt = 8 G*, x_gammat = sqrt(4 G*/E*) (our gamma_t / gamma_n = sqrt(S_t / S_n))
// nu is any value in [0, 0.5): only E's mixing uses it. Throws std::invalid_argument when the
// damping lies outside what tsuji can give.
GranularCoeffs pair_granular(const dem::PairCoeffs& c, double poisson);
// The same for fix wall/gran, whose hertz/material takes E/(2(1 - nu)): E = 2 (1 - nu) E*.
GranularCoeffs wall_granular(const dem::PairCoeffs& c, double poisson);
// "hertz/material E e nu tangential mindlin kt xg mu damping tsuji" (17 significant digits)
std::string granular_keywords(const GranularCoeffs& g);

}  // namespace maic::dem_lammps
