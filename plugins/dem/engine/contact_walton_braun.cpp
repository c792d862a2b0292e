#include "engine/contact_walton_braun.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace maic::dem {

namespace {

constexpr double kPi = 3.14159265358979323846;

// x^gamma for x in [0, 1]: the thesis's gamma = 1/3 by cbrt (the exact cube root, and cheaper
// than pow), the ends without a call
double power(double x, double gamma) {
  if (x == 1.0 || gamma == 0.0) return 1.0;
  if (x == 0.0) return 0.0;
  if (gamma == 1.0 / 3.0) return std::cbrt(x);
  return std::pow(x, gamma);
}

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
  return k;
}

double WaltonBraun::collision_time(const Params&, const PairMix& mix, const Coeffs& k) {
  return kPi * std::sqrt(mix.m_eff / k.k1);
}

double WaltonBraun::elastic_energy(const PairMix&, const Coeffs& k, const ContactHistory& h,
                                   double alpha) {
  if (alpha >= h.alpha_max) return 0.5 * k.k1 * alpha * alpha;
  const double a0 = h.alpha_max * (1.0 - k.k1 / k.k2);
  return alpha > a0 ? 0.5 * k.k2 * (alpha - a0) * (alpha - a0) : 0.0;
}

double walton_braun_normal(ContactHistory& h, double alpha, double k1, double k2) {
  if (alpha >= h.alpha_max) {
    h.alpha_max = alpha;
    return k1 * alpha;  // loading branch
  }
  const double alpha0 = h.alpha_max * (1.0 - k1 / k2);
  return std::max(0.0, k2 * (alpha - alpha0));  // unloading / reloading branch
}

// Reading of thesis eqs 4.6–4.15 (Walton 1993), step by step:
//  (7)  T_old is projected on the current tangent plane and rescaled to |T_old|;
//       t = T/|T| (if T = 0, the direction of the new displacement: all of it counts as
//       "parallel", loading from T* = 0 with K_T = K0).
//  (8)  ds: relative tangential surface displacement during the step (caller).
//  (9,10) ds_par = ds.t (signed scalar), ds_perp = ds - ds_par t.
//  (11) T* <- T* F_N^n / F_N^{n-1} (only T* is rescaled, as in the thesis).
//  (6)  "T increasing" means ds_par > 0 (loading along the existing friction), "decreasing"
//       ds_par < 0. When the sense changes, T* <- T (the turning point). Then
//         increasing: K_T = K0 (1 - (T - T*)/(mu F_N - T*))^gamma
//         decreasing: K_T = K0 (1 - (T* - T)/(mu F_N + T*))^gamma
//       with the bracket clamped to [0, 1] (K_T = 0 once a branch reaches its sliding limit).
//  (12) T_par = T + K_T ds_par.
//  (13) If ds_par < 0 and T_par < 0 the friction has reversed: t <- -t, T_par <- -T_par,
//       T* <- -T*, and the sense becomes "increasing" in the new direction (the stiffness is
//       then continuous through T = 0).
//  (14) T_perp = K0 ds_perp (fresh displacement, no memory).
//  (15) T' = T_par t + T_perp, capped at mu F_N (scaled back to that magnitude).
Eigen::Vector3d walton_tangential(ContactHistory& h, const Eigen::Vector3d& n,
                                  const Eigen::Vector3d& ds, double fn, double k0, double mu,
                                  double gamma) {
  Eigen::Vector3d tv = h.t;
  const double tmag = tv.norm();
  tv -= n * n.dot(tv);  // eq 7
  const double pn = tv.norm();
  double tcur = 0.0;
  Eigen::Vector3d that = Eigen::Vector3d::Zero();
  if (pn > 0.0 && tmag > 0.0) {
    that = tv / pn;
    tcur = tmag;
  } else {
    const double dsn = ds.norm();
    if (dsn > 0.0) that = ds / dsn;
  }
  const double limit = mu * std::max(fn, 0.0);
  if (h.fn_prev > 0.0) h.tstar *= std::max(fn, 0.0) / h.fn_prev;  // eq 11

  const double dpar = ds.dot(that);                // eq 9
  const Eigen::Vector3d dperp = ds - dpar * that;  // eq 10
  if (dpar != 0.0) {
    const int dir = dpar > 0.0 ? 1 : -1;
    if (dir != h.dir) {  // turning point
      h.tstar = tcur;
      h.dir = dir;
    }
  }
  double kt = 0.0;  // eq 6
  if (h.dir > 0) {
    const double den = limit - h.tstar;
    if (den > 0.0) kt = k0 * power(std::clamp(1.0 - (tcur - h.tstar) / den, 0.0, 1.0), gamma);
  } else {
    const double den = limit + h.tstar;
    if (den > 0.0) kt = k0 * power(std::clamp(1.0 - (h.tstar - tcur) / den, 0.0, 1.0), gamma);
  }
  double tpar = tcur + kt * dpar;  // eq 12
  if (dpar < 0.0 && tpar < 0.0) {  // eq 13: reversal
    that = -that;
    tpar = -tpar;
    h.tstar = -h.tstar;
    h.dir = 1;
  }
  Eigen::Vector3d tn = tpar * that + k0 * dperp;  // eqs 14, 15
  const double tnn = tn.norm();
  if (tnn > limit) tn *= (tnn > 0.0 ? limit / tnn : 0.0);
  h.t = tn;
  return tn;
}

}  // namespace maic::dem
