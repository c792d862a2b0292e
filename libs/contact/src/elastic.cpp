#include "maic/contact/elastic.hpp"

#include <cmath>
#include <numbers>

namespace maic::contact {

double k_constant(double E, double nu) {
  return (1.0 - nu * nu) / (std::numbers::pi * E);
}

double k_constant_printed(double E, double nu) {
  return (1.0 - nu) / (std::numbers::pi * E);
}

double contact_modulus_K(double k1, double k2) {
  return 4.0 / (3.0 * std::numbers::pi * (k1 + k2));
}

double reduced_modulus(double E1, double nu1, double E2, double nu2) {
  return 1.0 / ((1.0 - nu1 * nu1) / E1 + (1.0 - nu2 * nu2) / E2);
}

double effective_radius(double R1, double R2) {
  if (std::isinf(R1)) return R2;
  if (std::isinf(R2)) return R1;
  return R1 * R2 / (R1 + R2);
}

}  // namespace maic::contact
