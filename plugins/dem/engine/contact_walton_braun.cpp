#include "engine/contact_walton_braun.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace maic::dem {

namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

WaltonBraun::Coeffs WaltonBraun::pair_coeffs(const Params& p, const Material& a, const Material& b,
                                             const PairMix& mix, const PairOverride* over) {
  if (!(a.kn > 0.0 && b.kn > 0.0))
    throw std::invalid_argument("dem: Walton–Braun needs Material::kn > 0 (loading stiffness)");
  Coeffs k;
  k.k1 = 2.0 * a.kn * b.kn / (a.kn + b.kn);
  if (over && !std::isnan(over->kn)) {
    if (!(over->kn > 0.0)) throw std::invalid_argument("dem: pair stiffness must be > 0");
    k.k1 = over->kn;
  }
  k.k2 = k.k1 / (mix.restitution * mix.restitution);  // e = sqrt(K1/K2) (eq 4.5, ERRATA M24)
  k.k0 = p.kt_ratio * k.k1;
  k.unload = 1.0 - k.k1 / k.k2;
  return k;
}

double WaltonBraun::collision_time(const Params&, const PairMix& mix, const Coeffs& k) {
  return kPi * std::sqrt(mix.m_eff / k.k1);
}

double WaltonBraun::elastic_energy(const PairMix&, const Coeffs& k, const ContactHistory& h,
                                   double alpha) {
  if (alpha >= h.alpha_max) return 0.5 * k.k1 * alpha * alpha;
  const double a0 = h.alpha_max * k.unload;
  return alpha > a0 ? 0.5 * k.k2 * (alpha - a0) * (alpha - a0) : 0.0;
}

}  // namespace maic::dem
