// Rogers & Reed elastic-plastic impact of a guest sphere on a host, and the JKR adhesion energies
// that follow it: Rogers & Reed 1984, J. Phys. D 17:677, as used in thesis chapter 3 (eqs 3.1-3.9,
// section 3.2). SI throughout. The original paper was not available: the corrected formulas are
// re-derived from Hertz impact theory (ERRATA M13-M23), not quoted from it.
//
// Model assumptions (all from the thesis/Rogers-Reed):
// - the host is much heavier than the guest (m* = m_guest) and the plastic zone lies in the softer
//   body with no work hardening;
// - R in h_e, Q_e, Q_pe, r_p, H_p is the guest radius (the thesis's "radius of the smaller
//   particle"), not R_C; for a 100 nm guest on a 100 um host the difference is 0.1 %;
// - small deformation: r_p^2 = 2 R H_p needs H_p << R. The result carries H_p_over_R and a
//   `valid` flag (H_p < R) so callers can count out-of-range impacts (ERRATA I28).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/contact_mechanics.hpp"

namespace maic::impact {

struct RogersReedInput {
  // Which equations: `corrected` are the physically consistent forms (ERRATA column (c));
  // `thesis` is the recipe that reproduces the numbers printed in section 3.2 (column (b')).
  enum class Formulas { corrected, thesis };
  static constexpr double kGravity = 9.81;  // m/s^2, the thesis's g

  double guest_density = 0.0;  // kg/m^3 (the impacting particle)
  double guest_E = 0.0;        // Pa
  double guest_nu = 0.0;
  double host_E = 0.0;  // Pa
  double host_nu = 0.0;
  double guest_radius = 0.0;      // m
  double host_radius = kFlat;     // m; kFlat (infinity) = plane
  double yield_stress = 0.0;      // Pa: peak Hertz pressure at first yield of the softer body
  double velocity = 0.0;          // m/s, normal impact velocity (>= 0)
  std::optional<double> load;     // P0 [N]; default the guest's weight m g (exact m)
  double work_of_adhesion = 0.0;  // w = Dupre work of adhesion [J/m^2] (the thesis's Delta gamma)
  Formulas formulas = Formulas::corrected;
};

struct RogersReedResult {
  // Elastic constants actually used (1 - nu^2 in both modes, see rogers_reed()).
  double k1 = 0.0;  // guest, 1/Pa
  double k2 = 0.0;  // host, 1/Pa
  double K = 0.0;   // Pa
  // The thesis's (1 - nu) constants, reported only, never used downstream (ERRATA I13). Exact
  // values; the thesis truncates them (8.67716e9 is printed 8.6771e9).
  double k1_printed = 0.0;
  double k2_printed = 0.0;
  double K_printed = 0.0;

  double R_C = 0.0;   // effective radius R1 R2/(R1 + R2), m
  double m = 0.0;     // guest mass used in the energy balance, kg (thesis mode: 3 digits)
  double psi = 0.0;   // limiting elastic velocity, m/s
  double h_e = 0.0;   // approach of the centres at first yield, m
  double Q_e = 0.0;   // elastic energy in the annulus, J
  double Q_p = 0.0;   // energy dissipated in plastic deformation, J
  double Q_pe = 0.0;  // elastic energy stored in the plastic zone, J
  double r_p = 0.0;   // projected radius of the plastic zone, m
  double H_p = 0.0;   // depth of permanent deformation, m

  double P0 = 0.0;   // external load, N
  double P1 = 0.0;   // JKR apparent Hertz load, N
  double U_M = 0.0;  // JKR load ("mechanical") energy P0 delta, J
  double U_S = 0.0;  // JKR surface energy w pi a^2, J
  // The thesis's "total adhesive energy" U_M + U_S: magnitudes of two of the three JKR energy
  // terms at equilibrium under P0. It omits the stored elastic energy U_E and is neither the JKR
  // total energy nor a work of separation. Independent of v (ERRATA I24).
  double U_T = 0.0;

  bool elastic = true;      // v < psi: no plastic deformation
  double H_p_over_R = 0.0;  // small-deformation check, H_p / guest radius
  bool valid = true;        // H_p < guest radius; beyond, r_p^2 = 2 R H_p has no meaning

  // Thesis mode: quantities whose printed value no recipe reproduces from the thesis's inputs
  // ("P1", "U_M", "U_S"). The correct values are returned for them, never invented ones.
  std::vector<std::string> not_reproducible;
  std::vector<std::string> notes;  // human-readable explanations (thesis mode)
};

// psi = (2 pi/(3K))^2 (2/(5 rho))^(1/2) y^(5/2) [m/s]: Bitter's limiting elastic velocity, the
// impact speed at which the peak Hertz pressure reaches y. Thesis eq 3.1 prints y^0.5 and the
// sample line (2 pi/(pi K))^2 (ERRATA M13, I12). K [Pa], rho [kg/m^3], y [Pa].
double rogers_reed_psi(double K, double density, double yield_stress);

// h_e = (2 pi y/(3K))^2 R [m]: Hertz approach at first yield (thesis eq 3.3, whose lower-case k
// is K; ERRATA M14). Consistent with psi: m psi^2/2 = (4/15) pi y R h_e^2 (M15).
double rogers_reed_h_e(double K, double yield_stress, double R);

// JKR apparent load P1 = P0 + 3 pi w R_C + [(P0 + 3 pi w R_C)^2 - P0^2]^(1/2) [N] (JKR 1971;
// thesis eq 3.9, which misses the "+": ERRATA M23, I20). Real for P0 >= -3 pi w R_C / 2.
double rogers_reed_P1(double P0, double w, double R_C);

// U_M = P0 (P1^(2/3) + 2 P0 P1^(-1/3)) / (3 K^(2/3) R_C^(1/3)) [J] = P0 delta, delta the JKR
// approach (thesis eq 3.7; ERRATA M22). Zero when P0 = 0.
double rogers_reed_U_M(double P0, double P1, double K, double R_C);

// U_S = w pi (R_C P1 / K)^(2/3) [J] = w pi a^2 with the JKR contact radius a (thesis eq 3.8).
double rogers_reed_U_S(double w, double P1, double K, double R_C);

// Plastic (v >= psi) or elastic (v < psi) impact with the JKR energies. Corrected mode: the
// energy balance m v^2/2 = Q_e + Q_pe + Q_p with Q_pe = (15 Q_e Q_p/4)^(1/2) (ERRATA M18-M21),
// exact zeros below psi (I16). Thesis mode (ERRATA section 3 column (b')): the same (1 - nu^2) K,
// psi and h_e; m rounded to 3 digits; x = ((2mv^2 - m psi^2/8)^(1/2) - (15 m psi^2/8)^(1/2))/2
// squared whatever its sign (below psi: the negative root; below psi/4, not real: zeros);
// Q_pe = (15 Q_e Q_p/4)^(1/2); P0 from the exact m; P1, U_M, U_S correct and listed in
// not_reproducible.
// Throws std::invalid_argument on non-physical input.
RogersReedResult rogers_reed(const RogersReedInput& in);

// Number of impacts to cover a fraction of the host surface with plastic zones of radius r_p.
// The thesis (end of section 3.2, Fig 3.3) takes the angle 2 alpha subtended at the host centre by
// the chord AB = 2 r_p (sin alpha = r_p/R_h) and divides the arc 0.4 * 2 pi by it: a 1-D count for
// a 2-D area (ERRATA I25). The area count is fraction * 4 pi R_h^2 / (pi r_p^2). Both ignore
// overlap, so they are lower bounds. r_p <= R_h, in m.
struct CoverageEstimate {
  double two_alpha = 0.0;     // rad
  double impacts_arc = 0.0;   // thesis: fraction * 2 pi / (2 alpha)
  double impacts_area = 0.0;  // correct: fraction * 4 R_h^2 / r_p^2
};
CoverageEstimate rogers_reed_coverage(double r_p, double host_radius, double fraction = 0.4);

}  // namespace maic::impact
