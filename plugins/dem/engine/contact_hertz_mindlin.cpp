#include "engine/contact_hertz_mindlin.hpp"

#include <stdexcept>

namespace maic::dem {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Dimensionless damped Hertz ODE (see header), RK4 with h = 2e-4; exit values are linearly
// interpolated at x = 0.
struct HertzRun {
  double e, tau;
};

HertzRun integrate_hertz(double c) {
  auto acc = [c](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -xp * std::sqrt(xp) - c * std::sqrt(std::sqrt(xp)) * v;
  };
  const double h = 2e-4;
  double x = 0.0, v = 1.0, t = 0.0;
  for (int it = 0; it < 10000000; ++it) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    const double xn = x + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
    const double vn = v + h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    if (xn <= 0.0 && t > 0.0) {
      const double s = x / (x - xn);  // fraction of the step to x = 0
      return {-(v + s * (vn - v)), t + s * h};
    }
    x = xn;
    v = vn;
    t += h;
  }
  throw std::runtime_error("dem: Hertz restitution integration did not terminate");
}

}  // namespace

double hertz_restitution_from_c(double c, double* duration) {
  const HertzRun r = integrate_hertz(c);
  if (duration) *duration = r.tau;
  return r.e;
}

double hertz_c_exact(double e) {
  if (!(e > 0.0 && e <= 1.0)) throw std::invalid_argument("dem: restitution must be in (0, 1]");
  if (e == 1.0) return 0.0;
  double lo = 0.0, hi = 1.0;
  while (hertz_restitution_from_c(hi) > e) hi *= 2.0;
  for (int it = 0; it < 60 && hi - lo > 1e-12; ++it) {
    const double mid = 0.5 * (lo + hi);
    (hertz_restitution_from_c(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double hertz_c_liggghts(double e) {
  const double le = std::log(e);
  return std::sqrt(5.0) * std::fabs(le) / std::sqrt(le * le + kPi * kPi);
}

HertzMindlin::Coeffs HertzMindlin::pair_coeffs(const Params& p, const Material& a,
                                               const Material& b, const PairMix& mix,
                                               const PairOverride*) {
  Coeffs k;
  k.e_eff =
      1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs + (1.0 - b.poisson * b.poisson) / b.youngs);
  k.g_eff = 1.0 / (2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.youngs +
                   2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.youngs);
  const double cc = p.damping == HertzDamping::Exact ? hertz_c_exact(mix.restitution)
                                                     : hertz_c_liggghts(mix.restitution);
  k.beta = cc / std::sqrt(5.0);
  constexpr double k2s56 = 1.8257418583505538;  // 2 sqrt(5/6)
  k.gn_c = k2s56 * k.beta * std::sqrt(2.0 * k.e_eff * mix.m_eff);
  k.gt_c = k2s56 * k.beta * std::sqrt(8.0 * k.g_eff * mix.m_eff);
  return k;
}

// Undamped Hertz collision time at v_ref: t_c = tau_c (m*/(k v^{1/2}))^{2/5},
// k = 4/3 E* sqrt(R*), tau_c = dimensionless duration (2.943...).
double HertzMindlin::collision_time(const Params& p, const PairMix& mix, const Coeffs& k) {
  static const double tau_c = [] {
    double t = 0.0;
    hertz_restitution_from_c(0.0, &t);
    return t;
  }();
  const double kh = 4.0 / 3.0 * k.e_eff * std::sqrt(mix.r_eff);
  return tau_c * std::pow(mix.m_eff / (kh * std::sqrt(p.v_ref)), 0.4);
}

double HertzMindlin::elastic_energy(const PairMix& mix, const Coeffs& k, const ContactHistory&,
                                    double alpha) {
  return 8.0 / 15.0 * k.e_eff * std::sqrt(mix.r_eff) * std::pow(alpha, 2.5);
}

}  // namespace maic::dem
