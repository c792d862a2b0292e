#include "engine/kinetic.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "maic/contact/hertz_impact.hpp"

namespace maic::coating {

double carnahan_starling_g0(double nu) {
  if (!(nu >= 0 && nu < 0.6))
    throw std::domain_error("carnahan_starling_g0: solid fraction must be in [0, 0.6)");
  const double u = 1 - nu;
  return (1 - nu / 2) / (u * u * u);
}

double enskog_collision_frequency(double n, double d, double T, double g0) {
  if (!(n >= 0 && d > 0 && T >= 0 && g0 >= 1))
    throw std::invalid_argument("enskog_collision_frequency: need n >= 0, d > 0, T >= 0, g0 >= 1");
  return 4 * n * d * d * g0 * std::sqrt(std::numbers::pi * T);
}

double host_host_collision_rate(const std::vector<Slab>& slabs, double d) {
  double rate = 0;
  for (const Slab& s : slabs) {
    if (!(s.volume > 0)) throw std::invalid_argument("host_host_collision_rate: slab volume <= 0");
    const double omega =
        enskog_collision_frequency(s.n, d, s.T, carnahan_starling_g0(s.solid_fraction));
    rate += s.volume * s.n * omega / 2;
  }
  return rate;
}

double maxwellian_mean_patch_area(double T, double m_star, double R_eff, double E_star) {
  if (!(T >= 0)) throw std::invalid_argument("maxwellian_mean_patch_area: T must be >= 0");
  const double a1 = contact::hertz_impact(1.0, m_star, R_eff, E_star).contact_radius;
  return std::numbers::pi * a1 * a1 * std::pow(4 * T, 0.4) * std::tgamma(1.4);
}

}  // namespace maic::coating
