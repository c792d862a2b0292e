// Adhesive and non-adhesive contact of two spheres: Hertz, DMT, JKR, Maugis–Dugdale and the
// fully plastic Maugis–Pollock limit (thesis ch. 1 and sec. 4.4.1). SI throughout: loads P in N
// (positive = compressive), w the Dupré work of adhesion in J/m^2 (ERRATA §1: w, not the surface
// energy gamma = w/2), R_eff in m (effective_radius() in maic/contact/elastic.hpp), K = 4E*/3 in Pa
// (contact_modulus_K()), hardness H and stresses in Pa. All elastic theories assume small strain:
// a << R_eff, which the thesis's guest contact at host-host forces violates (ERRATA I41).
// Invalid parameters throw std::invalid_argument; a load outside a theory's range throws
// std::domain_error.
#pragma once

#include <string_view>

namespace maic::contact {

// --- Hertz --------------------------------------------------------------------------------

// a^3 = P R_eff / K [m]. Hertz 1882 (Johnson, Contact Mechanics, eq 4.22: a^3 = 3PR/(4E*)).
// Thesis eq 4.42 in two-body form (ERRATA M2). Valid for P >= 0, a << R_eff.
double hertz_contact_radius(double P, double R_eff, double K);

// a^3 = (3/8) ((1 - nu^2)/E) F D [m]: thesis eq 4.42 as printed. It is Hertz for two identical
// spheres of diameter D (R_eff = D/4, K = 2E/(3(1 - nu^2))), i.e. host-host; a guest-host
// contact needs both materials (hertz_contact_radius). Valid for F >= 0, a << D.
double hertz_contact_radius_identical_spheres(double F, double E, double nu, double D);

// Mutual approach delta = a^2 / R_eff [m] (Hertz 1882). Thesis eq 4.43, alpha = 3 pi theta F
// /(4a), is the same thing once a^3 = F R_eff/K (ERRATA M3). Valid for Hertz and DMT contacts.
double hertz_overlap(double a, double R_eff);

// --- DMT and JKR --------------------------------------------------------------------------

// a^3 = R_eff (P + 2 pi w R_eff) / K [m]. Derjaguin, Muller & Toporov 1975 (J. Colloid
// Interface Sci. 53:314): a Hertz contact loaded additionally by the adhesion outside it. The
// thesis (sec. 4.4.1) uses plain Hertz eq 4.42 and drops 2 pi w R (ERRATA M4, I34).
// Valid for P >= -2 pi w R_eff and Tabor parameter mu < 0.1 (stiff, small, weakly adhesive).
double dmt_contact_radius(double P, double w, double R_eff, double K);

// a^3 = (R/K) {P + 3 pi w R + sqrt(6 pi w R P + (3 pi w R)^2)} [m]. Johnson, Kendall &
// Roberts 1971 (Proc. R. Soc. A 324:301); thesis eqs 1.6, 2.6, 4.44 (ERRATA M5). The stable
// branch under load control, P >= -1.5 pi w R; below that there is no contact (domain_error).
// Valid for mu > 5 (compliant, large, strongly adhesive).
double jkr_contact_radius(double P, double w, double R_eff, double K);

// a0^3 = 6 pi w R_eff^2 / K [m], the JKR radius at zero load (JKR 1971; thesis eq 2.6).
double jkr_contact_radius_zero_load(double w, double R_eff, double K);

// Load-controlled separation force 1.5 pi w R_eff [N, magnitude]. JKR 1971; thesis eq 1.10 and
// sec. 4.4.1. (The ch. 1 text's 3 pi w R holds only if its symbol were gamma = w/2: ERRATA M6, I1.)
double jkr_pull_off(double w, double R_eff);

// Separation force 2 pi w R_eff [N, magnitude]. DMT 1975; thesis sec. 4.4.1; equal to Bradley's
// 4 pi gamma R (1932, thesis eq 1.1) for gamma = w/2 (ERRATA M6).
double dmt_pull_off(double w, double R_eff);

// --- Fully plastic contact ----------------------------------------------------------------

// H = 3 Y [Pa]: the mean pressure of a fully plastic indentation (Tabor 1951, The Hardness of
// Metals). Y is the yield stress of the body that yields, i.e. the softer one. Valid for
// elastic-perfectly-plastic solids once the plastic zone reaches the surface.
double hardness_from_yield(double Y);

// pi a^2 H = P + 2 pi w R_eff, so a = sqrt((P + 2 pi w R)/(pi H)) [m]; a ∝ R^{1/2} at P = 0.
// Maugis & Pollock 1984 (Acta Metall. 32:1323), fully plastic limit; thesis eq 4.45 writes
// H = 3Y with alumina's Y = 70 MPa, but the yielding body is the PMMA host (ERRATA M7, I36).
// Valid for P >= -2 pi w R and a contact that is fully plastic (mean pressure reaches H).
double maugis_pollock_contact_radius(double P, double w, double R_eff, double H);

// --- Elastic-adhesive transition ----------------------------------------------------------

// mu = (R w^2 / (E*^2 z0^3))^{1/3} [-], E* the reduced modulus in Pa, z0 the equilibrium
// separation in m. Tabor 1977 (J. Colloid Interface Sci. 58:2): elastic neck height over the
// range of the surface forces. Johnson & Greenwood 1997 map: mu < 0.1 DMT, mu > 5 JKR.
double tabor_parameter(double w, double R_eff, double E_star, double z0);

// sigma0 = 16 w / (9 sqrt(3) z0) [Pa], the peak of the Lennard-Jones (9-3) surface traction
// that Maugis 1992 gives the Dugdale stress. Its range h = w/sigma0 = 0.9743 z0 is the
// "h = 0.97 z0" of Maugis; with this sigma0, lambda = 1.1570 mu exactly.
double dugdale_stress(double w, double z0);

// lambda = 2 sigma0 (R / (pi w K^2))^{1/3} [-] (Maugis 1992, J. Colloid Interface Sci.
// 150:243); = sigma0 (9R/(2 pi w E*^2))^{1/3}. Valid for any sigma0 > 0, w > 0.
double maugis_parameter(double sigma0, double w, double R_eff, double K);

// lambda / mu = (32/(9 sqrt 3)) (9/(16 pi))^{1/3} = 1.1570 when sigma0 = dugdale_stress().
// (With h = 0.97 z0 exactly the factor would be (2/0.97)(9/(16 pi))^{1/3} = 1.1621.)
double maugis_parameter_from_tabor(double mu);

enum class AdhesionRegime { kDMT, kMaugisDugdale, kJKR };

// Johnson & Greenwood 1997 (J. Colloid Interface Sci. 192:326) adhesion map, on the Tabor
// parameter: mu < 0.1 DMT, mu > 5 JKR, otherwise the Maugis-Dugdale transition.
AdhesionRegime classify_adhesion_regime(double mu);
std::string_view adhesion_regime_name(AdhesionRegime regime);

// --- Maugis–Dugdale (Maugis 1992) ---------------------------------------------------------
// Non-dimensional variables: A = a (K/(pi w R^2))^{1/3}, Pbar = P/(pi w R), m = c/a with c the
// outer radius of the Dugdale zone. Maugis's eqs (1)
//   (lambda A^2/2)[s + (m^2-2) atan s] + (4 lambda^2 A/3)[s atan s - m + 1] = 1,
// s = sqrt(m^2 - 1), and (2) Pbar = A^3 - lambda A^2 [s + m^2 atan s]. lambda -> infinity is
// JKR (Pbar_c = 1.5), lambda -> 0 is DMT (Pbar_c = 2). Solved for 1e-4 <= lambda <= 1e4.

// m at a given A > 0 (eq 1, bracketed bisection; f is increasing in m).
double maugis_dugdale_m(double A, double lambda);

// Pbar(A) from eqs (1) and (2), on either branch.
double maugis_dugdale_load_coefficient(double A, double lambda);

// A on the branch that is stable under load control, for Pbar >= -Pbar_c (domain_error below).
double maugis_dugdale_radius_coefficient(double Pbar, double lambda);

struct MaugisDugdalePullOff {
  double force;        // load-controlled separation force pi w R Pbar_c [N], magnitude
  double coefficient;  // Pbar_c in [1.5, 2]: -min Pbar(A)
  double A;            // non-dimensional contact radius at separation (0 in the DMT limit)
};

// Pull-off coefficient -min_A Pbar(A) (the first minimum from the large-A side) [-].
double maugis_dugdale_pull_off_coefficient(double lambda);

// Pull-off force and coefficient [N, -]; valid for w >= 0, R_eff > 0, 1e-4 <= lambda <= 1e4.
MaugisDugdalePullOff maugis_dugdale_pull_off(double w, double R_eff, double lambda);

// Contact radius a [m] at load P [N] on the load-controlled stable branch. Valid for
// P >= -Pbar_c pi w R; w = 0 gives Hertz. Same small-strain limits as JKR/DMT.
double maugis_dugdale_contact_radius(double P, double w, double R_eff, double K, double lambda);

}  // namespace maic::contact
