// The Walton–Braun contact laws of one step (thesis eqs 4.5–4.15; Walton & Braun 1986, Walton
// 1993), inlined into the force loops (as calls their results went through memory): the normal
// latching spring and Walton's friction. A resting wall contact takes one square root a step:
// the projection on the tangent plane keeps |T| where n.T = 0 (a wall's tangents have no normal
// component), and |T'| is compared squared with the cap (sqrt_exceeds). Same bits as the forms
// with three roots.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "engine/contact_base.hpp"
#include "engine/cube_root.hpp"

namespace maic::dem {

namespace detail {

// x^gamma for x in [0, 1]: the thesis's gamma = 1/3 by cube_root (inline, cube_root.hpp;
// cheaper than pow and than a call to cbrt), the ends without a call
inline double power(double x, double gamma) {
  if (x == 1.0 || gamma == 0.0) return 1.0;
  if (x == 0.0) return 0.0;
  if (gamma == 1.0 / 3.0) return cube_root(x);
  return std::pow(x, gamma);
}

}  // namespace detail

// Walton–Braun normal force (thesis eq 4.5; Walton & Braun 1986) [N]:
//   loading (alpha >= alpha_max): F = K1 alpha; unloading: F = max(0, K2 (alpha - alpha0)),
//   alpha0 = alpha_max (1 - K1/K2) so that F is continuous at alpha_max; e = sqrt(K1/K2)
//   (ERRATA M24). Reloading after partial unloading follows the K2 line back up to K1 alpha.
//   unload = 1 - K1/K2 (WaltonBraun::Coeffs, computed once per pair type).
inline double walton_braun_normal(ContactHistory& h, double alpha, double k1, double k2,
                                  double unload) {
  if (alpha >= h.alpha_max) {
    h.alpha_max = alpha;
    return k1 * alpha;  // loading branch
  }
  const double alpha0 = h.alpha_max * unload;
  return std::max(0.0, k2 * (alpha - alpha0));  // unloading / reloading branch
}
inline double walton_braun_normal(ContactHistory& h, double alpha, double k1, double k2) {
  return walton_braun_normal(h, alpha, k1, k2, 1.0 - k1 / k2);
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
// ds: relative tangential surface displacement of j w.r.t. i during the step [m]; fn: current
// normal force [N]. Returns the friction force on i [N], its |.|^2 in ft2 [N^2], and updates h.
[[gnu::always_inline]] inline Eigen::Vector3d walton_tangential(ContactHistory& h,
                                                                const Eigen::Vector3d& n,
                                                                const Eigen::Vector3d& ds,
                                                                double fn, double k0, double mu,
                                                                double gamma, double& ft2) {
  Eigen::Vector3d tv = h.t;
  const double tmag = std::sqrt(tv.squaredNorm());  // Eigen's norm()
  const double nt = n.dot(tv);
  tv -= n * nt;  // eq 7
  // n.T = 0: each component changes by -n_k 0 (a zero), so |tv| is tmag, without a root
  const double pn = nt == 0.0 ? tmag : tv.norm();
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
    if (den > 0.0)
      kt = k0 * detail::power(std::clamp(1.0 - (tcur - h.tstar) / den, 0.0, 1.0), gamma);
  } else {
    const double den = limit + h.tstar;
    if (den > 0.0)
      kt = k0 * detail::power(std::clamp(1.0 - (h.tstar - tcur) / den, 0.0, 1.0), gamma);
  }
  double tpar = tcur + kt * dpar;  // eq 12
  if (dpar < 0.0 && tpar < 0.0) {  // eq 13: reversal
    that = -that;
    tpar = -tpar;
    h.tstar = -h.tstar;
    h.dir = 1;
  }
  Eigen::Vector3d tn = tpar * that + k0 * dperp;  // eqs 14, 15
  ft2 = tn.squaredNorm();
  if (sqrt_exceeds(ft2, limit)) {  // |T'| > mu F_N: back to the cap (the root only here)
    const double tnn = std::sqrt(ft2);
    tn *= (tnn > 0.0 ? limit / tnn : 0.0);
    ft2 = tn.squaredNorm();
  }
  h.t = tn;
  return tn;
}
inline Eigen::Vector3d walton_tangential(ContactHistory& h, const Eigen::Vector3d& n,
                                         const Eigen::Vector3d& ds, double fn, double k0, double mu,
                                         double gamma) {
  double ft2;
  return walton_tangential(h, n, ds, fn, k0, mu, gamma, ft2);
}

}  // namespace maic::dem
