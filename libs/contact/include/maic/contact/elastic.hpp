// Elastic constants of a two-body contact, in the JKR (1971) notation that thesis chapters 1
// and 3 use. SI throughout: moduli in Pa, radii in m.
#pragma once

#include <limits>

namespace maic::contact {

inline constexpr double kFlat = std::numeric_limits<double>::infinity();  // radius of a plane

// k_i = (1 - nu_i^2) / (pi E_i) [1/Pa]. JKR 1971; thesis eq 1.9. (Thesis eq 2.8 and chapter 3
// print 1 - nu: ERRATA M1, I3, I13.)
double k_constant(double youngs_modulus, double poisson_ratio);

// The same with the thesis's printed (1 - nu) [1/Pa], only for reproducing its printed K.
double k_constant_printed(double youngs_modulus, double poisson_ratio);

// K = 4 / (3 pi (k1 + k2)) [Pa]; K = 4 E*/3. JKR 1971; thesis eq 1.8.
double contact_modulus_K(double k1, double k2);

// E* with 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 [Pa] (Hertz 1882; Johnson, Contact Mechanics).
double reduced_modulus(double E1, double nu1, double E2, double nu2);

// R_eff = R1 R2 / (R1 + R2) [m]; R2 = kFlat gives R1 (sphere on a plane). Thesis "R_C".
double effective_radius(double R1, double R2);

}  // namespace maic::contact
