#include "engine/contact.hpp"

#include <algorithm>
#include <cmath>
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

// x^gamma for x in [0, 1]: the thesis's gamma = 1/3 by cbrt (the exact cube root, and cheaper
// than pow), the ends without a call
double power(double x, double gamma) {
  if (x == 1.0 || gamma == 0.0) return 1.0;
  if (x == 0.0) return 0.0;
  if (gamma == 1.0 / 3.0) return std::cbrt(x);
  return std::pow(x, gamma);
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

PairCoeffs make_pair_coeffs(const Params& p, const Material& a, const Material& b, double m_eff,
                            double r_eff, const PairOverride* over) {
  PairCoeffs c;
  c.m_eff = m_eff;
  c.r_eff = r_eff;
  c.restitution = 0.5 * (a.restitution + b.restitution);
  c.friction = 0.5 * (a.friction + b.friction);
  if (over && !std::isnan(over->restitution)) c.restitution = over->restitution;
  if (over && !std::isnan(over->friction)) c.friction = over->friction;
  if (!(c.friction >= 0.0)) throw std::invalid_argument("dem: friction must be >= 0");
  if (!(c.restitution > 0.0 && c.restitution <= 1.0))
    throw std::invalid_argument("dem: restitution must be in (0, 1]");
  if (p.model == NormalModel::WaltonBraun) {
    if (!(a.kn > 0.0 && b.kn > 0.0))
      throw std::invalid_argument("dem: Walton–Braun needs Material::kn > 0 (loading stiffness)");
    c.k1 = 2.0 * a.kn * b.kn / (a.kn + b.kn);
    if (over && !std::isnan(over->kn)) {
      if (!(over->kn > 0.0)) throw std::invalid_argument("dem: pair stiffness must be > 0");
      c.k1 = over->kn;
    }
    c.k2 = c.k1 / (c.restitution * c.restitution);  // e = sqrt(K1/K2) (eq 4.5, ERRATA M24)
    c.k0 = p.kt_ratio * c.k1;
    // t_c = pi sqrt(m*/K1): loading half-period of the linear spring [s]
    c.collision_time = kPi * std::sqrt(m_eff / c.k1);
  } else {
    c.e_eff =
        1.0 / ((1.0 - a.poisson * a.poisson) / a.youngs + (1.0 - b.poisson * b.poisson) / b.youngs);
    c.g_eff = 1.0 / (2.0 * (2.0 - a.poisson) * (1.0 + a.poisson) / a.youngs +
                     2.0 * (2.0 - b.poisson) * (1.0 + b.poisson) / b.youngs);
    const double cc = p.damping == HertzDamping::Exact ? hertz_c_exact(c.restitution)
                                                       : hertz_c_liggghts(c.restitution);
    c.beta = cc / std::sqrt(5.0);
    constexpr double k2s56 = 1.8257418583505538;  // 2 sqrt(5/6)
    c.gn_c = k2s56 * c.beta * std::sqrt(2.0 * c.e_eff * m_eff);
    c.gt_c = k2s56 * c.beta * std::sqrt(8.0 * c.g_eff * m_eff);
    // Undamped Hertz collision time at v_ref: t_c = tau_c (m*/(k v^{1/2}))^{2/5},
    // k = 4/3 E* sqrt(R*), tau_c = dimensionless duration (2.943...).
    static const double tau_c = [] {
      double t = 0.0;
      hertz_restitution_from_c(0.0, &t);
      return t;
    }();
    const double k = 4.0 / 3.0 * c.e_eff * std::sqrt(r_eff);
    c.collision_time = tau_c * std::pow(m_eff / (k * std::sqrt(p.v_ref)), 0.4);
  }
  return c;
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

double normal_elastic_energy(const Params& p, const PairCoeffs& c, const ContactHistory& h,
                             double alpha) {
  if (alpha <= 0.0) return 0.0;
  if (p.model == NormalModel::WaltonBraun) {
    if (alpha >= h.alpha_max) return 0.5 * c.k1 * alpha * alpha;
    const double a0 = h.alpha_max * (1.0 - c.k1 / c.k2);
    return alpha > a0 ? 0.5 * c.k2 * (alpha - a0) * (alpha - a0) : 0.0;
  }
  return 8.0 / 15.0 * c.e_eff * std::sqrt(c.r_eff) * std::pow(alpha, 2.5);
}

}  // namespace maic::dem
