// Elastic (Hertz) impact of two spheres: the peak overlap, force and contact radius, and the
// contact duration, from the normal relative speed at first touch. SI throughout. Used where a
// collision's real-material load is rebuilt from its impact speed (a DEM with softened springs,
// ERRATA I40), and for kinetic-theory estimates of contact areas.
#pragma once

namespace maic::contact {

struct HertzImpact {
  double overlap;         // delta_max [m]
  double force;           // F_max [N]
  double contact_radius;  // a_max = sqrt(R_eff delta_max) [m]
  double duration;        // time from first touch to separation [s]
};

// Johnson, Contact Mechanics (1985), sec. 11.4, eqs 11.22-11.24, from the energy balance
// (1/2) m* v^2 = (8/15) E* sqrt(R_eff) delta_max^{5/2}:
//   delta_max = (15 m* v^2 / (16 E* sqrt(R_eff)))^{2/5},
//   F_max = (4/3) E* sqrt(R_eff) delta_max^{3/2},
//   t_c = 2 (delta_max / v) * integral_0^1 dx / sqrt(1 - x^{5/2}) = 2.9432 delta_max / v.
// v: normal relative speed [m/s] >= 0; m_star = m1 m2/(m1 + m2) [kg]; R_eff [m]; E_star [Pa]
// (reduced_modulus() in elastic.hpp). Valid for elastic, frictionless, quasi-static impacts
// (v far below the elastic wave speed) and a << R_eff. v = 0 gives zeros (duration 0).
HertzImpact hertz_impact(double v, double m_star, double R_eff, double E_star);

}  // namespace maic::contact
