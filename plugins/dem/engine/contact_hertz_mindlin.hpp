// Hertz–Mindlin contact with damping (Hertz 1882; Mindlin 1949; damping Tsuji, Tanaka & Ishida
// 1992 or the LIGGGHTS 'hertz' form, Params::damping) and a Coulomb cap. A normal model as
// contact_models.hpp lists them (the recipe is in contact.hpp): the word that selects it, its
// pair coefficients, its force of one step, its collision time and its stored energy.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <string_view>

#include "engine/contact_base.hpp"
#include "engine/params.hpp"

namespace maic::dem {

// Dimensionless Hertz collision with damping: x'' = -x^{3/2} - c x^{1/4} x', x(0)=0, x'(0)=1.
// Returns the restitution -x'(end) and (optionally) the dimensionless duration.
double hertz_restitution_from_c(double c, double* duration = nullptr);
// Inverse of the above by bisection (|error| < 1e-10 in e).
double hertz_c_exact(double e);
// LIGGGHTS closed form expressed as the same c: c = sqrt(5) |ln e| / sqrt(ln^2 e + pi^2).
double hertz_c_liggghts(double e);

struct HertzMindlin {
  static constexpr std::string_view kName = "hertz_mindlin";  // dem.device's contact_model
  static constexpr std::string_view kDoc = "Hertz-Mindlin";
  // A material's springs are its moduli (Material::youngs, poisson), not a stiffness.
  static constexpr bool kTakesStiffness = false;
  static constexpr std::string_view kStiffnessLabel = "E*", kStiffnessUnit = "Pa";
  static constexpr std::string_view kCollisionTimeNote = " at v_ref";  // t_c depends on speed

  struct Coeffs {
    double e_eff = 0.0, g_eff = 0.0;  // E*, G* [Pa]
    double beta = 0.0;                // gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*) [-]
    // 2 sqrt(5/6) beta sqrt(2 E* m*) and 2 sqrt(5/6) beta sqrt(8 G* m*): gamma_n, gamma_t
    // divided by (R* alpha)^(1/4), so that a contact takes one square root for both
    // [N s/m^(3/2)]
    double gn_c = 0.0, gt_c = 0.0;
  };

  // E* = 1/((1-nu_i^2)/E_i + (1-nu_j^2)/E_j); G* = 1/(2(2-nu_i)(1+nu_i)/E_i +
  // 2(2-nu_j)(1+nu_j)/E_j); beta = c(e)/sqrt(5) with c from hertz_c_exact or hertz_c_liggghts
  // (Params::damping). A pair override's stiffness (Walton–Braun's) does not apply.
  static Coeffs pair_coeffs(const Params& p, const Material& a, const Material& b,
                            const PairMix& mix, const PairOverride* over);
  // The undamped Hertz collision time at Params::v_ref [s]
  static double collision_time(const Params& p, const PairMix& mix, const Coeffs& k);
  static double stiffness(const Coeffs& k) { return k.e_eff; }  // the tables' E* [Pa]

  // Normal and tangential force of one step (fn, ft, ft2, ftn at the cap); vn, vt: normal and
  // tangential relative velocity [m/s], dt [s]. Inlined into the force loops (see contact.hpp).
  //
  // Hertz normal with damping (Hertz 1882; Tsuji et al. 1992; LIGGGHTS 'hertz'):
  //   S_n = 2 E* sqrt(R* alpha), k_n = 4/3 E* sqrt(R* alpha) [N/m],
  //   F_n = k_n alpha - gamma_n vn, gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*) [N s/m]
  // Mindlin tangential (Mindlin 1949, no-slip stiffness): S_t = 8 G* sqrt(R* alpha) [N/m],
  //   shear history s += vt dt (rotated into the tangent plane, magnitude kept),
  //   sticking: F_t = S_t s + gamma_t vt, gamma_t = 2 sqrt(5/6) beta sqrt(S_t m*);
  //   sliding (|S_t s| > mu F_n+): the spring alone at the cap, s rescaled to it, no dashpot.
  // The spring alone decides sliding, as in LIGGGHTS's 'tangential history' model, so that the
  // spring is never reset against the slip: capping spring + dashpot and resetting the spring
  // to (cap - dashpot)/S_t (Luding 2008 eq. 21; LAMMPS pair granular) stores, at the first
  // instants of an oblique contact where the dashpot alone exceeds mu F_n, a spring of
  // magnitude ~ alpha^(-1/4) against the slip, so the outcome depends on where the first touch
  // falls on the time grid. Unlike LIGGGHTS the total stays within Coulomb's mu F_n+ while
  // sticking too (the dashpot's excess is cut, the spring kept), and the bound is the
  // compressive force max(F_n, 0), not |F_n|: a damped contact's tensile tail is the
  // dashpot's artefact, not a load that friction could act against.
  [[gnu::always_inline]] static ContactResult force(const Params& /*p*/, const PairMix& mix,
                                                    const Coeffs& k, ContactHistory& h,
                                                    const Eigen::Vector3d& n, double alpha,
                                                    double vn, const Eigen::Vector3d& vt,
                                                    double dt) {
    ContactResult r;
    const double sq = std::sqrt(mix.r_eff * alpha);
    const double st = 8.0 * k.g_eff * sq;
    const double kn = 4.0 / 3.0 * k.e_eff * sq;
    // gamma_n = 2 sqrt(5/6) beta sqrt(S_n m*) = gn_c (R* alpha)^(1/4), gamma_t likewise
    const double q4 = std::sqrt(sq);
    const double gn = k.gn_c * q4;
    const double gt = k.gt_c * q4;
    r.fn = kn * alpha - gn * vn;
    // rotate the shear history into the current tangent plane, keeping its magnitude
    Eigen::Vector3d s = h.t;
    const double s2 = s.squaredNorm();
    s -= n * n.dot(s);
    const double sp2 = s.squaredNorm();
    // (a history already in the plane, as on a wall, keeps its magnitude without a root)
    if (sp2 > 0.0 && sp2 != s2) s *= std::sqrt(s2 / sp2);
    s += vt * dt;
    const double lim = mix.friction * std::max(r.fn, 0.0);
    Eigen::Vector3d ft = st * s;
    double ft2 = ft.squaredNorm();
    if (sqrt_exceeds(ft2, lim)) {  // sliding: the spring at the cap, s consistent with it
      const double ftn = std::sqrt(ft2);
      ft *= lim / ftn;
      s = ft * (1.0 / st);
      ft2 = lim * lim;
      r.ftn = lim;
    } else {  // sticking: spring and dashpot, within the cap
      ft += gt * vt;
      ft2 = ft.squaredNorm();
      if (sqrt_exceeds(ft2, lim)) {
        const double ftn = std::sqrt(ft2);
        ft *= lim / ftn;
        ft2 = lim * lim;
        r.ftn = lim;
      }
    }
    h.t = s;
    r.ft = ft;
    r.ft2 = ft2;
    return r;
  }

  // The normal spring's energy at overlap alpha > 0 [J]: 8/15 E* sqrt(R*) alpha^{5/2} (Hertz
  // 1882: the integral of k_n alpha).
  static double elastic_energy(const PairMix& mix, const Coeffs& k, const ContactHistory& h,
                               double alpha);
};

}  // namespace maic::dem
