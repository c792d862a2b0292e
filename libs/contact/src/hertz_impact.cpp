#include "maic/contact/hertz_impact.hpp"

#include <cmath>
#include <stdexcept>

namespace maic::contact {

namespace {
// integral_0^1 dx / sqrt(1 - x^{5/2}) = sqrt(pi) Gamma(7/5) / Gamma(9/10) (Johnson 1985,
// sec. 11.4: t_c = 2.94 delta_max / v).
const double kHalfDurationFactor =
    std::sqrt(3.14159265358979323846) * std::tgamma(1.4) / std::tgamma(0.9);
}  // namespace

HertzImpact hertz_impact(double v, double m_star, double R_eff, double E_star) {
  if (!(v >= 0 && std::isfinite(v)))
    throw std::invalid_argument("hertz_impact: impact speed v must be finite and >= 0");
  if (!(m_star > 0 && R_eff > 0 && E_star > 0) || !std::isfinite(m_star) || !std::isfinite(R_eff) ||
      !std::isfinite(E_star))
    throw std::invalid_argument("hertz_impact: need finite m* > 0, R_eff > 0, E* > 0");
  const double sqrtR = std::sqrt(R_eff);
  const double delta = std::pow(15.0 * m_star * v * v / (16.0 * E_star * sqrtR), 0.4);
  HertzImpact out;
  out.overlap = delta;
  out.force = 4.0 / 3.0 * E_star * sqrtR * std::pow(delta, 1.5);
  out.contact_radius = std::sqrt(R_eff * delta);
  out.duration = v > 0 ? 2.0 * kHalfDurationFactor * delta / v : 0.0;
  return out;
}

}  // namespace maic::contact
