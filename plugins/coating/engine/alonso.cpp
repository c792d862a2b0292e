#include "engine/alonso.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace maic::coating {

double sites_hexagonal(double host_diameter, double guest_diameter) {
  if (!(host_diameter > 0 && guest_diameter > 0))
    throw std::invalid_argument("sites_hexagonal: diameters must be > 0");
  if (!(guest_diameter < host_diameter))
    throw std::invalid_argument("sites_hexagonal: the guest must be smaller than the host");
  const double r = host_diameter / guest_diameter + 1;
  return 2 * std::numbers::pi / std::sqrt(3.0) * r * r;
}

double sites_random(double n_hex, double lambda) {
  if (!(lambda > 1 && lambda <= 4.0 / 3.0))
    throw std::invalid_argument("sites_random: lambda must be in (1, 4/3]");
  return n_hex / (lambda * lambda);
}

double per_host_collision_rate(std::size_t host_host_collisions, std::size_t hosts, double window) {
  if (hosts == 0) throw std::invalid_argument("per_host_collision_rate: no hosts");
  if (!(window > 0) || !std::isfinite(window))
    throw std::invalid_argument("per_host_collision_rate: the window must be > 0 and finite");
  return 2.0 * static_cast<double>(host_host_collisions) / (static_cast<double>(hosts) * window);
}

double alonso_quality(double transfer_probability, double gamma, double t, double sites) {
  if (!(transfer_probability >= 0 && transfer_probability <= 1))
    throw std::invalid_argument("alonso_quality: P_t must be in [0, 1]");
  if (!(gamma >= 0 && t >= 0 && sites > 0))
    throw std::invalid_argument("alonso_quality: need gamma >= 0, t >= 0, N > 0");
  return -std::expm1(-2 * transfer_probability * gamma * t / sites);
}

}  // namespace maic::coating
